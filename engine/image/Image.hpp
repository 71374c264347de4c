#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace illum {

// Row 0 is the top of the image (file order); GL readbacks are flipped on the way in.
template <class T>
struct Image {
  int width = 0, height = 0;
  std::vector<T> rgb;  // 3 per pixel
  T* at(int x, int y) { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
  const T* at(int x, int y) const { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
};
using HdrImage = Image<float>;         // linear radiance
using LdrImage = Image<std::uint8_t>;  // 8-bit sRGB

// The bytes of a PNG (8-bit sRGB) or an OpenEXR file (half float, NaN and Inf removed), for
// OutputFiles.
std::string encodePng(const LdrImage& image);
std::string encodeExr(const HdrImage& image);
// One PNG through OutputFiles: checked, written beside `file` and renamed into place.
void writePng(const LdrImage& image, const std::filesystem::path& file);
LdrImage readPng(const std::filesystem::path& file);

}  // namespace illum
