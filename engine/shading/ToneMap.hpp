#pragma once
// The tone maps and the sRGB encode of shaders/tonemap.frag in double precision: what an 8-bit
// pixel of radiance x is (docs/lighting.md, "Output"), for the tests. Change both or neither.
#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/vec3.hpp>

namespace illum::reference {

using glm::dvec3;

inline dvec3 pbrNeutral(dvec3 c) {
  const double start = 0.8 - 0.04, desaturation = 0.15, d = 1.0 - start;
  const double x = std::min({c.r, c.g, c.b});
  c -= x < 0.08 ? x - 6.25 * x * x : 0.04;
  const double peak = std::max({c.r, c.g, c.b});
  if (peak < start) return c;
  const double newPeak = 1.0 - d * d / (peak + d - start);
  c *= newPeak / peak;
  const double g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
  return c * (1.0 - g) + dvec3(newPeak) * g;
}

// operator: 0 clamp, 1 reinhard, 2 aces (Narkowicz), 3 PBR Neutral (ToneMap's order)
inline dvec3 toneMap(int op, const dvec3& x) {
  const auto unit = [](const dvec3& v) { return glm::clamp(v, dvec3(0.0), dvec3(1.0)); };
  if (op == 1) return x / (1.0 + x);
  if (op == 2) return unit((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14));
  if (op == 3) return pbrNeutral(x);
  return unit(x);
}

inline double srgbEncode(double c) {
  return c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

}  // namespace illum::reference
