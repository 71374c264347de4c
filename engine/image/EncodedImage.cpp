#include "image/EncodedImage.hpp"

#include "util/Errors.hpp"

#include <stb/stb_image.h>
#include <zlib.h>
#include <algorithm>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

namespace illum {

namespace {

std::uint32_t bigEndian(std::span<const std::uint8_t> b, std::size_t at, int n) {
  std::uint32_t v = 0;
  for (int i = 0; i < n; ++i) v = v << 8 | b[at + static_cast<std::size_t>(i)];
  return v;
}

bool startsWith(std::span<const std::uint8_t> b, std::string_view magic) {
  return b.size() >= magic.size() && std::memcmp(b.data(), magic.data(), magic.size()) == 0;
}

// What the bytes look like, for the message that refuses them.
std::string formatName(std::span<const std::uint8_t> b) {
  if (startsWith(b, "GIF8")) return "a GIF";
  if (startsWith(b, "BM")) return "a BMP";
  if (startsWith(b, "RIFF") && b.size() >= 12 && std::memcmp(b.data() + 8, "WEBP", 4) == 0)
    return "a WebP (EXT_texture_webp)";
  if (startsWith(b, "\xabKTX")) return "a KTX2 (KHR_texture_basisu)";
  if (startsWith(b, "8BPS")) return "a PSD";
  if (startsWith(b, "#?RADIANCE") || startsWith(b, "#?RGBE")) return "an HDR";
  if (startsWith(b, "P") && b.size() > 1 && b[1] >= '1' && b[1] <= '7') return "a PNM";
  return "neither PNG nor JPEG (a TGA has no signature)";
}

[[noreturn]] void refuse(const std::string& why) { throw Error(why); }

// The size limit first (a huge header is "too large" before it is a lie), then the data's.
void check(const ImageHeader& h, long double need, std::uint64_t have, std::uint64_t maxSide) {
  if (static_cast<std::uint64_t>(h.width) > maxSide ||
      static_cast<std::uint64_t>(h.height) > maxSide)
    refuse("it is " + std::to_string(h.width) + "x" + std::to_string(h.height) +
           ", over the limit of " + std::to_string(maxSide) + " texels a side");
  if (static_cast<long double>(have) < need)
    refuse("its " + h.format + " header claims " + std::to_string(h.width) + "x" +
           std::to_string(h.height) + " pixels, which take at least " +
           std::to_string(static_cast<std::uint64_t>(need)) +
           " bytes of image data encoded; the image has " + std::to_string(have));
}

// A PNG's image data: its IDAT chunks, walked from the signature to IEND (ancillary
// chunks, which a padded file could fill, do not count). A chunk whose length runs past the data is
// refused: stb_image allocates a chunk's claimed length before it reads it (gigabytes from a
// 158-byte file, found by fuzzing).
std::vector<std::span<const std::uint8_t>> idatChunks(std::span<const std::uint8_t> b) {
  std::vector<std::span<const std::uint8_t>> idat;
  for (std::size_t at = 8; at + 8 <= b.size();) {
    const std::uint64_t length = bigEndian(b, at, 4);
    const std::string type(reinterpret_cast<const char*>(b.data() + at + 4), 4);
    if (b.size() - at < 12 || length > b.size() - at - 12)
      refuse("a PNG whose " + excerpt(type) + " chunk claims " + std::to_string(length) +
             " bytes, past the end of its " + std::to_string(b.size()) + "-byte data");
    if (type == "IDAT") idat.push_back(b.subspan(at + 8, static_cast<std::size_t>(length)));
    if (type == "IEND") break;
    at += 12 + static_cast<std::size_t>(length);
  }
  return idat;
}

std::uint64_t idatBytes(std::span<const std::uint8_t> b) {
  std::uint64_t total = 0;
  for (const auto& chunk : idatChunks(b)) total += chunk.size();
  return total;
}

// The bytes a PNG's pixels take once inflated: each row a filter byte and its packed samples (an
// interlaced image's seven passes add at most a filter byte and a partial byte per row and pass).
std::uint64_t pngRawBytes(std::uint32_t w, std::uint32_t h, int channels, int depth,
                          bool interlaced) {
  const std::uint64_t rows = std::uint64_t{h} * (1 + (std::uint64_t{w} * channels * depth + 7) / 8);
  return interlaced ? rows + std::uint64_t{h} * 14 + 64 : rows;
}

ImageHeader png(std::span<const std::uint8_t> b, std::uint64_t maxSide) {
  // signature, then IHDR first: length 13, "IHDR", width, height, depth, colour type, ...
  if (b.size() < 33 || bigEndian(b, 8, 4) != 13 || std::memcmp(b.data() + 12, "IHDR", 4) != 0)
    refuse("a PNG whose IHDR header is missing or cut short");
  const std::uint32_t w = bigEndian(b, 16, 4), h = bigEndian(b, 20, 4);
  const int depth = b[24], type = b[25];
  const int channels = type == 0   ? 1
                       : type == 2 ? 3
                       : type == 3 ? 1
                       : type == 4 ? 2
                       : type == 6 ? 4
                                   : 0;
  const bool depthOk = type == 3 ? (depth == 1 || depth == 2 || depth == 4 || depth == 8)
                       : type == 0
                           ? (depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16)
                           : (depth == 8 || depth == 16);
  if (channels == 0 || !depthOk)
    refuse("a PNG with colour type " + std::to_string(type) + " and bit depth " +
           std::to_string(depth) + ", which PNG does not define");
  if (w == 0 || h == 0 || w > 0x7fffffffu || h > 0x7fffffffu)
    refuse("a PNG of " + std::to_string(w) + "x" + std::to_string(h) + " pixels");
  ImageHeader header{"PNG", static_cast<int>(w), static_cast<int>(h), type == 3 ? 3 : channels};
  header.rawBytes = pngRawBytes(w, h, channels, depth, b[28] != 0);
  // Deflate expands at most 1032 times.
  check(header, static_cast<long double>(header.rawBytes) / 1032, idatBytes(b), maxSide);
  return header;
}

// A JPEG's bytes of entropy-coded data: everything from its first scan (SOS) on, found by walking
// the marker segments after the frame header (comments and tables, which a padded file could fill,
// do not count). 0 where no scan follows.
std::uint64_t scanBytes(std::span<const std::uint8_t> b, std::size_t at) {
  while (at + 4 <= b.size() && b[at] == 0xff) {
    const int marker = b[at + 1];
    if (marker == 0xff) {
      ++at;
      continue;
    }
    if (marker == 0xd9) return 0;  // the end, before any scan
    const std::size_t length = bigEndian(b, at + 2, 2);
    if (length < 2) return 0;
    if (marker == 0xda) return at + 2 + length <= b.size() ? b.size() - (at + 2 + length) : 0;
    at += 2 + length;
  }
  return 0;
}

ImageHeader jpeg(std::span<const std::uint8_t> b, std::uint64_t maxSide) {
  std::size_t at = 2;
  while (at + 4 <= b.size()) {
    if (b[at] != 0xff) refuse("a JPEG whose markers are malformed before its frame header");
    const int marker = b[at + 1];
    if (marker == 0xff) {  // fill byte
      ++at;
      continue;
    }
    if (marker == 0x01 || (marker >= 0xd0 && marker <= 0xd8)) {  // no length
      at += 2;
      continue;
    }
    if (marker == 0xd9 || marker == 0xda)
      refuse("a JPEG with no frame header (SOF) before its image data");
    const std::size_t length = bigEndian(b, at + 2, 2);
    if (length < 2) refuse("a JPEG with a marker segment shorter than its length field");
    const bool frame =
        marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc;
    if (!frame) {
      at += 2 + length;
      continue;
    }
    if (marker > 0xc2)
      refuse(
          "a JPEG coded as SOF" + std::to_string(marker - 0xc0) +
          " (lossless, hierarchical or arithmetic); only baseline and progressive JPEGs are read");
    if (at + 2 + length > b.size() || length < 8) refuse("a JPEG whose frame header is cut short");
    const std::uint32_t h = bigEndian(b, at + 5, 2), w = bigEndian(b, at + 7, 2);
    const int n = b[at + 9];
    if (w == 0 || h == 0)
      refuse("a JPEG of " + std::to_string(w) + "x" + std::to_string(h) + " pixels");
    if ((n != 1 && n != 3 && n != 4) || length < 8 + 3 * static_cast<std::size_t>(n))
      refuse("a JPEG frame header with " + std::to_string(n) + " components");
    int hmax = 1, vmax = 1;
    for (int c = 0; c < n; ++c) {
      const int s = b[at + 11 + 3 * static_cast<std::size_t>(c)];
      if ((s >> 4) < 1 || (s >> 4) > 4 || (s & 15) < 1 || (s & 15) > 4)
        refuse("a JPEG component with sampling factors outside 1..4");
      hmax = std::max(hmax, s >> 4), vmax = std::max(vmax, s & 15);
    }
    ImageHeader header{"JPEG", static_cast<int>(w), static_cast<int>(h), n == 1 ? 1 : 3};
    const std::uint64_t scanned = scanBytes(b, at + 2 + length);
    // Every 8x8 block of every component is coded, each with at least one bit (its DC code).
    std::uint64_t blocks = 0;
    for (int c = 0; c < n; ++c) {
      const int s = b[at + 11 + 3 * static_cast<std::size_t>(c)];
      const std::uint64_t cw = (std::uint64_t{w} * (s >> 4) + hmax - 1) / hmax;
      const std::uint64_t ch = (std::uint64_t{h} * (s & 15) + vmax - 1) / vmax;
      blocks += ((cw + 7) / 8) * ((ch + 7) / 8);
    }
    check(header, static_cast<long double>(blocks) / 8, scanned, maxSide);
    return header;
  }
  refuse("a JPEG cut short before its frame header");
}

// Whether a PNG's IDAT stream inflates to at most `raw` bytes (and is valid zlib): stb_image
// inflates all of it, up to gigabytes from a 1x1 header, before it compares the size. Streamed
// through a small buffer, so nothing of that size is ever allocated.
bool inflatesWithin(std::span<const std::uint8_t> b, std::uint64_t raw) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return false;
  std::uint8_t out[1 << 16];
  std::uint64_t total = 0;
  int status = Z_OK;
  for (const auto& chunk : idatChunks(b)) {
    z.next_in = const_cast<Bytef*>(chunk.data());
    z.avail_in = static_cast<uInt>(chunk.size());
    while (z.avail_in > 0 && status == Z_OK) {
      z.next_out = out;
      z.avail_out = sizeof out;
      status = inflate(&z, Z_NO_FLUSH);
      total += sizeof out - z.avail_out;
      if (total > raw) status = Z_DATA_ERROR;
      if (status == Z_BUF_ERROR) {  // no progress without more input: the next chunk
        status = Z_OK;
        break;
      }
    }
    if (status != Z_OK) break;
  }
  inflateEnd(&z);
  return (status == Z_OK || status == Z_STREAM_END) && total <= raw;
}

}  // namespace

ImageHeader readImageHeader(std::span<const std::uint8_t> bytes, std::uint64_t maxSide) {
  if (startsWith(bytes, "\x89PNG\r\n\x1a\n")) return png(bytes, maxSide);
  if (startsWith(bytes, "\xff\xd8\xff")) return jpeg(bytes, maxSide);
  refuse(formatName(bytes) + ": glTF 2.0 images are PNG or JPEG");
}

std::vector<std::uint8_t> decodeRgba8(std::span<const std::uint8_t> bytes) {
  if (bytes.size() > 0x7fffffff) return {};  // stb_image takes an int
  ImageHeader header;
  try {
    header = readImageHeader(bytes, std::numeric_limits<std::uint64_t>::max());
  } catch (const Error&) {
    return {};
  }
  if (header.format == "PNG" && !inflatesWithin(bytes, header.rawBytes))
    throw Error("its PNG data is not valid zlib, or inflates past the " +
                std::to_string(header.rawBytes) + " bytes its " + std::to_string(header.width) +
                "x" + std::to_string(header.height) + " pixels take (a decompression bomb)");
  int w = 0, h = 0, c = 0;
  const std::unique_ptr<unsigned char, void (*)(void*)> pixels(
      stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &w, &h, &c, 4),
      &stbi_image_free);
  if (!pixels || w != header.width || h != header.height) return {};
  return {pixels.get(),
          pixels.get() + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4};
}

}  // namespace illum
