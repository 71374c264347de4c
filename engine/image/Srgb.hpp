#pragma once
#include <cstdint>
#include <vector>

namespace illum {

// IEC 61966-2-1's decode of an sRGB-encoded value in [0, 1], exactly (docs/lighting.md,
// "Textures"): c <= 0.04045 ? c/12.92 : ((c + 0.055)/1.055)^2.4.
double srgbToLinear(double encoded);

// RGBA8 texels with sRGB colour as RGBA16F half floats (GL_HALF_FLOAT): the colour decoded
// exactly, within half precision's 2^-11 (relative 4.9e-4, under docs/lighting.md's 1e-3), and the
// alpha, linear, as it is.
std::vector<std::uint16_t> linearHalfsFromSrgb(const std::uint8_t* rgba8, std::size_t texels);

}  // namespace illum
