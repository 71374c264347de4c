#include "image/Srgb.hpp"

#include <array>
#include <cmath>
#include <glm/gtc/packing.hpp>

namespace illum {

double srgbToLinear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

std::vector<std::uint16_t> linearHalfsFromSrgb(const std::uint8_t* rgba8, std::size_t texels) {
  // Every byte's half, decoded once: colour through the curve, alpha as it is.
  static const auto tables = [] {
    std::array<std::array<std::uint16_t, 256>, 2> t{};
    for (int i = 0; i < 256; ++i) {
      t[0][i] = glm::packHalf1x16(static_cast<float>(srgbToLinear(i / 255.0)));
      t[1][i] = glm::packHalf1x16(static_cast<float>(i / 255.0));
    }
    return t;
  }();
  std::vector<std::uint16_t> out(texels * 4);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = tables[i % 4 == 3][rgba8[i]];
  return out;
}

}  // namespace illum
