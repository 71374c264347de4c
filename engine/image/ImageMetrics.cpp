#include "image/ImageMetrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace illum {

namespace {
template <class T>
ErrorStats stats(const Image<T>& a, const Image<T>& b, double peak) {
  ErrorStats s;
  if (a.rgb.size() != b.rgb.size() || a.rgb.empty())
    return {std::numeric_limits<double>::infinity(), 0.0, 0.0};
  double sum = 0.0, squares = 0.0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    const double d = std::abs(static_cast<double>(a.rgb[i]) - static_cast<double>(b.rgb[i]));
    s.maxAbs = std::max(s.maxAbs, d);
    sum += d;
    squares += d * d;
  }
  const double n = static_cast<double>(a.rgb.size());
  s.meanAbs = sum / n;
  s.psnr = squares == 0.0 ? std::numeric_limits<double>::infinity()
                          : 10.0 * std::log10(peak * peak / (squares / n));
  return s;
}
}  // namespace

ErrorStats compareImages(const HdrImage& a, const HdrImage& reference, double peak) {
  return stats(a, reference, peak);
}
ErrorStats compareImages(const LdrImage& a, const LdrImage& reference) {
  return stats(a, reference, 255.0);
}

double fractionOver(const LdrImage& a, const LdrImage& b, int levels) {
  if (a.rgb.size() != b.rgb.size() || a.rgb.empty()) return 1.0;
  std::size_t over = 0;
  for (std::size_t p = 0; p < a.rgb.size(); p += 3) {
    bool differs = false;
    for (int c = 0; c < 3; ++c)
      differs = differs || std::abs(int(a.rgb[p + c]) - int(b.rgb[p + c])) > levels;
    over += differs;
  }
  return static_cast<double>(over) / static_cast<double>(a.rgb.size() / 3);
}

std::size_t areaAbove(const HdrImage& image, double fraction) {
  auto pixelMax = [&](std::size_t p) {
    return std::max({image.rgb[3 * p], image.rgb[3 * p + 1], image.rgb[3 * p + 2]});
  };
  const std::size_t pixels = image.rgb.size() / 3;
  float peak = 0.0f;
  for (std::size_t p = 0; p < pixels; ++p) peak = std::max(peak, pixelMax(p));
  std::size_t area = 0;
  for (std::size_t p = 0; p < pixels; ++p) area += peak > 0.0f && pixelMax(p) >= fraction * peak;
  return area;
}

}  // namespace illum
