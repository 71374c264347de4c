// libFuzzer target for the bytes of an image: the header checks every image passes before it is
// charged or kept (readImageHeader: PNG and JPEG only, the side limit, data that can hold the
// pixels claimed), then, for headers small enough to decode quickly, the decode the loader runs
// (decodeRgba8), whose result must be empty or exactly the header's size. An illum::Error is the
// expected answer to bad bytes; a crash, a sanitizer report, another exception, a wrong size or a
// timeout is a finding.
#include "image/EncodedImage.hpp"
#include "util/Errors.hpp"

#include <cstdint>
#include <cstdlib>
#include <span>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  try {
    const illum::ImageHeader header = illum::readImageHeader(bytes, 16384);
    if (header.width <= 0 || header.height <= 0 || header.width > 16384 || header.height > 16384)
      std::abort();  // the checks let through what they promise to refuse
    // Past a few megapixels a decode is slow, not wrong: the loader's texel budget bounds it.
    if (static_cast<std::uint64_t>(header.width) * static_cast<std::uint64_t>(header.height) >
        (1u << 22))
      return 0;
    const auto rgba = illum::decodeRgba8(bytes);
    if (!rgba.empty() && rgba.size() != static_cast<std::size_t>(header.width) * header.height * 4)
      std::abort();
  } catch (const illum::Error&) {
  }
  return 0;
}
