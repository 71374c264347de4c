#include "support/ImageCompare.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace illum::test {

namespace {
template <class T>
Difference compareImpl(const Image<T>& a, const Image<T>& b, double threshold) {
  Difference d;
  if (a.width != b.width || a.height != b.height) return {1e30, 1e30, 1.0, 0, 0};
  std::size_t over = 0;
  double sum = 0.0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      double pixelMax = 0.0;
      for (int c = 0; c < 3; ++c) {
        const double diff =
            std::abs(static_cast<double>(a.at(x, y)[c]) - static_cast<double>(b.at(x, y)[c]));
        sum += diff;
        pixelMax = std::max(pixelMax, std::isnan(diff) ? 1e30 : diff);
      }
      if (pixelMax > d.maxAbs) d.maxAbs = pixelMax, d.worstX = x, d.worstY = y;
      if (pixelMax > threshold) ++over;
    }
  const double pixels = static_cast<double>(a.width) * a.height;
  d.meanAbs = sum / (3.0 * pixels);
  d.fractionOver = static_cast<double>(over) / pixels;
  return d;
}
}  // namespace

Difference compare(const LdrImage& a, const LdrImage& b, int threshold) {
  return compareImpl(a, b, threshold);
}
Difference compare(const HdrImage& a, const HdrImage& b, double threshold) {
  return compareImpl(a, b, threshold);
}

std::string writeDiff(const LdrImage& a, const LdrImage& b, const std::string& name) {
  LdrImage diff{a.width, a.height, std::vector<std::uint8_t>(a.rgb.size())};
  for (std::size_t i = 0; i < a.rgb.size() && i < b.rgb.size(); ++i)
    diff.rgb[i] =
        static_cast<std::uint8_t>(std::min(255, 8 * std::abs(int(a.rgb[i]) - int(b.rgb[i]))));
  std::filesystem::create_directories(ILLUM_TEST_OUTPUT);
  const std::string base = std::string(ILLUM_TEST_OUTPUT) + "/" + name;
  writePng(diff, base + ".diff.png");
  writePng(a, base + ".actual.png");
  return base + ".diff.png";
}

bool allFinite(const HdrImage& image) {
  return std::all_of(image.rgb.begin(), image.rgb.end(), [](float v) { return std::isfinite(v); });
}

}  // namespace illum::test
