#pragma once
#include "image/Image.hpp"

#include <string>

namespace illum::test {

struct Difference {
  double maxAbs = 0.0;  // largest channel difference
  double meanAbs = 0.0;
  double fractionOver = 0.0;  // pixels with any channel differing by more than the threshold
  int worstX = 0, worstY = 0;
};

// Per-channel differences of two images of one size; `threshold` decides which pixels count as
// differing.
Difference compare(const LdrImage& a, const LdrImage& b, int threshold);
Difference compare(const HdrImage& a, const HdrImage& b, double threshold);

// Writes |a - b| (x8, for visibility) next to the test output and returns its path, for failure
// messages.
std::string writeDiff(const LdrImage& a, const LdrImage& b, const std::string& name);

bool allFinite(const HdrImage& image);

}  // namespace illum::test
