#pragma once
#include "image/Image.hpp"

namespace illum {

// Differences between two images of one size, over all channels (and, with a mask, only where it is
// set).
struct ErrorStats {
  double maxAbs = 0.0;
  double meanAbs = 0.0;
  double psnr = 0.0;  // dB against `peak`; +infinity when identical
};
ErrorStats compareImages(const HdrImage& a, const HdrImage& reference, double peak);
ErrorStats compareImages(const LdrImage& a, const LdrImage& reference);  // peak 255

// The share of pixels with any channel differing by more than `levels`.
double fractionOver(const LdrImage& a, const LdrImage& b, int levels);

// Pixels whose largest channel is at least `fraction` of the image's largest: the size of a
// highlight.
std::size_t areaAbove(const HdrImage& image, double fraction);

}  // namespace illum
