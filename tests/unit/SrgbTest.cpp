// The exact sRGB decode (engine/image/Srgb) that textures get wherever the GPU's is not exact.
#include "image/Srgb.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <glm/gtc/packing.hpp>

namespace illum {
namespace {

TEST(SrgbTest, TheCurveIsIec61966) {
  EXPECT_EQ(srgbToLinear(0.0), 0.0);
  EXPECT_DOUBLE_EQ(srgbToLinear(1.0), 1.0);
  EXPECT_DOUBLE_EQ(srgbToLinear(0.04045), 0.04045 / 12.92);  // the linear segment's end
  EXPECT_DOUBLE_EQ(srgbToLinear(0.5), std::pow(0.555 / 1.055, 2.4));
  // the two pieces meet (to the standard's rounding of its constants)
  EXPECT_NEAR(srgbToLinear(0.04045), std::pow((0.04045 + 0.055) / 1.055, 2.4), 1e-7);
}

// All 256 byte values, as the halves a texture is uploaded with: colour within 1e-3 relative of
// the exact curve, alpha linear.
TEST(SrgbTest, EveryByteDecodesWithinAThousandth) {
  std::vector<std::uint8_t> rgba;
  for (int i = 0; i < 256; ++i) {
    const auto b = static_cast<std::uint8_t>(i);
    rgba.insert(rgba.end(), {b, b, b, b});
  }
  const std::vector<std::uint16_t> halfs = linearHalfsFromSrgb(rgba.data(), 256);
  ASSERT_EQ(halfs.size(), 1024u);
  double worst = 0.0;
  for (int i = 0; i < 256; ++i) {
    const double exact = srgbToLinear(i / 255.0);
    for (int c = 0; c < 3; ++c) {
      const double got = glm::unpackHalf1x16(halfs[static_cast<std::size_t>(4 * i + c)]);
      if (i == 0)
        EXPECT_EQ(got, 0.0);
      else
        worst = std::max(worst, std::abs(got - exact) / exact);
    }
    EXPECT_NEAR(glm::unpackHalf1x16(halfs[static_cast<std::size_t>(4 * i + 3)]), i / 255.0,
                i / 255.0 * 5e-4)
        << "alpha " << i;
  }
  EXPECT_LE(worst, 1e-3);
  EXPECT_GT(worst, 0.0);  // halves round: not a comparison with itself
}

}  // namespace
}  // namespace illum
