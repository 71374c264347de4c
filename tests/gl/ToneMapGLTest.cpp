// The 8-bit image: exposure, each tone map (clamp, reinhard, aces, Khronos PBR Neutral) and the
// sRGB encode, against engine/shading/ToneMap.hpp in double, on flat planes of known radiance from
// deep shadow to far past white.
#include "shading/ToneMap.hpp"
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/Scenes.hpp"

#include <cmath>

namespace illum::test {
namespace {

class ToneMapGLTest : public GLTest {};

TEST_F(ToneMapGLTest, EachOperatorMapsRadianceAsItsFormula) {
  Material flat = shinyMaterial();  // ambient only: radiance = kd x La, flat over the plane
  flat.ks = glm::vec3(0.0f);
  flat.emissive = glm::vec3(0.0f);
  Scene scene = facingPlane(flat, kPlaneDistance);
  scene.defaultLight = false;
  const glm::dvec3 kd(*flat.kd);
  for (const ToneMap op : {ToneMap::Clamp, ToneMap::Reinhard, ToneMap::Aces, ToneMap::PbrNeutral})
    for (const double la : {0.02, 0.15, 0.9, 1.4, 3.0, 40.0}) {
      RenderSettings s = exactSettings(8, 8);
      s.tonemap = op;
      s.exposure = 1.5f;
      s.ambient = glm::vec3(static_cast<float>(la));
      const LdrImage ldr = renderLdr(scene, s);
      const glm::dvec3 mapped =
          reference::toneMap(static_cast<int>(op), 1.5 * kd * static_cast<double>(float(la)));
      for (int c = 0; c < 3; ++c) {
        const double expected = 255.0 * reference::srgbEncode(std::clamp(mapped[c], 0.0, 1.0));
        EXPECT_NEAR(ldr.rgb[static_cast<std::size_t>(4 * 8 * 3 + 4 * 3 + c)], expected, 1.0)
            << toString(op) << " La " << la << " channel " << c;
      }
    }
}

// PBR Neutral's two regimes, by hand: below 0.76 a colour only loses its small offset (x - 6.25
// x^2 of its darkest channel, 0.04 from 0.08 on); above, it compresses toward 1 and never reaches
// it.
TEST(ToneMapTest, PbrNeutralPassesDarkColoursAndCompressesBrightOnes) {
  using reference::pbrNeutral;
  const glm::dvec3 dark = pbrNeutral({0.5, 0.3, 0.05});
  EXPECT_NEAR(dark.r, 0.5 - (0.05 - 6.25 * 0.0025), 1e-12);
  EXPECT_NEAR(dark.b, 0.05 - (0.05 - 6.25 * 0.0025), 1e-12);
  const glm::dvec3 grey = pbrNeutral(glm::dvec3(0.5));
  EXPECT_NEAR(grey.g, 0.46, 1e-12);
  for (const double x : {1.0, 4.0, 100.0, 1e6}) {
    const glm::dvec3 bright = pbrNeutral(glm::dvec3(x));
    EXPECT_LT(bright.r, 1.0) << x;
    EXPECT_GT(bright.r, 0.76) << x;
  }
  EXPECT_LT(pbrNeutral(glm::dvec3(4.0)).r, pbrNeutral(glm::dvec3(100.0)).r);  // monotonic
}

}  // namespace
}  // namespace illum::test
