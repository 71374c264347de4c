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
};

// The header of `bytes`, or an Error saying why it is refused: another format (named where it is
// recognised), a header cut short or malformed, a side over `maxSide`, or data too short to hold
// the pixels the header claims. A PNG's deflate stream expands at most 1032 times, and every 8x8
// block of every JPEG component takes at least one bit, so a few hundred bytes cannot claim
// gigapixels.
ImageHeader readImageHeader(std::span<const std::uint8_t> bytes, std::uint64_t maxSide);

// The pixels as RGBA8, row 0 at the top: grey fills RGB, a missing alpha is opaque, 16-bit channels
// keep their high byte. Empty where the data does not decode to the header's size.
std::vector<std::uint8_t> decodeRgba8(std::span<const std::uint8_t> bytes,
                                      const ImageHeader& header);

}  // namespace illum
