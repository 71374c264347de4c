#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace illum {

// What an encoded image's header states, read without decoding it. glTF 2.0 images are PNG or
// JPEG (illum claims neither KHR_texture_basisu nor EXT_texture_webp).
struct ImageHeader {
  std::string format;  // "PNG" or "JPEG"
  int width = 0, height = 0, channels = 0;
  std::uint64_t rawBytes = 0;  // PNG: what its IDAT stream inflates to, at most
};

// The header of `bytes`, or an Error saying why it is refused: another format (named where it is
// recognised), a header cut short or malformed, a side over `maxSide`, or data too short to hold
// the pixels the header claims. A PNG's deflate stream expands at most 1032 times, and every 8x8
// block of every JPEG component takes at least one bit, so a few hundred bytes cannot claim
// gigapixels.
ImageHeader readImageHeader(std::span<const std::uint8_t> bytes, std::uint64_t maxSide);

// The pixels of an image whose header readImageHeader accepted, as RGBA8, row 0 at the top: grey
// fills RGB, a missing alpha is opaque, 16-bit channels keep their high byte. Empty where the data
// does not decode to the header's size; an Error where a PNG's data would inflate past its pixels
// (a decompression bomb behind a small header), found before stb_image inflates any of it.
std::vector<std::uint8_t> decodeRgba8(std::span<const std::uint8_t> bytes);

}  // namespace illum
