#include "image/EncodedImage.hpp"

#include "util/Errors.hpp"

#include <stb/stb_image.h>
#include <algorithm>
#include <cstring>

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
           std::to_string(static_cast<std::uint64_t>(need)) + " bytes encoded; the image has " +
           std::to_string(have));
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
  // Each row: a filter byte and its packed samples; deflate expands at most 1032 times.
  const std::uint64_t row = 1 + (std::uint64_t{w} * channels * depth + 7) / 8;
  check(header, static_cast<long double>(row) * h / 1032, b.size(), maxSide);
  return header;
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
    // Every 8x8 block of every component is coded, each with at least one bit (its DC code).
    std::uint64_t blocks = 0;
    for (int c = 0; c < n; ++c) {
      const int s = b[at + 11 + 3 * static_cast<std::size_t>(c)];
      const std::uint64_t cw = (std::uint64_t{w} * (s >> 4) + hmax - 1) / hmax;
      const std::uint64_t ch = (std::uint64_t{h} * (s & 15) + vmax - 1) / vmax;
      blocks += ((cw + 7) / 8) * ((ch + 7) / 8);
    }
    check(header, static_cast<long double>(blocks) / 8, b.size(), maxSide);
    return header;
  }
  refuse("a JPEG cut short before its frame header");
}

}  // namespace

ImageHeader readImageHeader(std::span<const std::uint8_t> bytes, std::uint64_t maxSide) {
  if (startsWith(bytes, "\x89PNG\r\n\x1a\n")) return png(bytes, maxSide);
  if (startsWith(bytes, "\xff\xd8\xff")) return jpeg(bytes, maxSide);
  refuse(formatName(bytes) + ": glTF 2.0 images are PNG or JPEG");
}

std::vector<std::uint8_t> decodeRgba8(std::span<const std::uint8_t> bytes,
                                      const ImageHeader& header) {
  int w = 0, h = 0, c = 0;
  if (bytes.size() > 0x7fffffff) return {};  // stb_image takes an int
  unsigned char* pixels =
      stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &w, &h, &c, 4);
  if (!pixels) return {};
  std::vector<std::uint8_t> out;
  if (w == header.width && h == header.height)
    out.assign(pixels, pixels + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  stbi_image_free(pixels);
  return out;
}

}  // namespace illum
