// --exposure auto (docs/lighting.md, "Output"): the exposure is key / exp(mean log Y) over the
// pixels at least EXPOSURE_DARKEST, computed here from the frame's own HDR image in double; it
// makes the image independent of the lights' scale; a frame with no lit pixel keeps exposure 1;
// and the viewer's adaptation goes its share of the way in log space.
#include "render/Renderer.hpp"
#include "scene/SceneFile.hpp"
#include "shading/ToneMap.hpp"
#include "shared/bindings.h"
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/Models.hpp"
#include "support/Scenes.hpp"

#include <cmath>

namespace illum::test {
namespace {

class ExposureGLTest : public GLTest {};

double expectedExposure(const HdrImage& hdr, double key) {
  double sum = 0.0, counted = 0.0;
  for (std::size_t i = 0; i < hdr.rgb.size(); i += 3) {
    const double y = 0.2126 * hdr.rgb[i] + 0.7152 * hdr.rgb[i + 1] + 0.0722 * hdr.rgb[i + 2];
    if (y >= EXPOSURE_DARKEST) sum += std::log(y), ++counted;
  }
  return counted > 0 ? key / std::exp(sum / counted) : 1.0;
}

RenderSettings autoExposed(int width, int height) {
  RenderSettings s = exactSettings(width, height);
  s.autoExposure = true;
  return s;
}

TEST_F(ExposureGLTest, TheExposureBringsTheLogAverageToTheKey) {
  const Scene scene = loadScene(sample("spot_and_sun.gltf"));
  for (const float key : {0.18f, 0.5f})
    for (const int k : {1, 2}) {
      RenderSettings s = autoExposed(72, 48);
      s.exposureKey = key;
      s.supersample = k;
      s.tonemap = ToneMap::Reinhard;
      Renderer r(scene, s);
      r.render();
      const HdrImage hdr = r.readHdr();
      const double expected = expectedExposure(hdr, key);
      EXPECT_NEAR(r.exposure() / expected, 1.0, 1e-4) << "key " << key << " K " << k;
      // and the tone map applies it: every pixel as the double reference maps it
      const LdrImage ldr = r.readLdr();
      for (std::size_t i = 0; i < hdr.rgb.size(); i += 3) {
        const glm::dvec3 mapped =
            reference::toneMap(static_cast<int>(ToneMap::Reinhard),
                               expected * glm::dvec3(hdr.rgb[i], hdr.rgb[i + 1], hdr.rgb[i + 2]));
        for (int c = 0; c < 3; ++c)
          ASSERT_NEAR(ldr.rgb[i + c], 255.0 * reference::srgbEncode(mapped[c]), 1.0)
              << "pixel " << i / 3;
      }
    }
}

// A sun 100 times as bright gives the same 8-bit image: auto exposure undoes the scale.
TEST_F(ExposureGLTest, TheImageDoesNotDependOnTheLightsScale) {
  Material m = shinyMaterial();
  m.emissive = glm::vec3(0.0f);
  Scene scene = facingPlane(m, kPlaneDistance);
  scene.lights.push_back({"sun", directionalLight({0.3f, -0.2f, -1.0f}, 1.0f)});
  RenderSettings s = autoExposed(40, 30);
  s.ambient = glm::vec3(0.0f);
  const LdrImage dim = renderLdr(scene, s);
  std::get<DirectionalLight>(scene.lights[0].kind).intensity = 100.0f;
  const LdrImage bright = renderLdr(scene, s);
  s.autoExposure = false;
  const LdrImage fixed = renderLdr(scene, s);
  double worst = 0.0, saturated = 0.0;
  for (std::size_t i = 0; i < dim.rgb.size(); ++i) {
    worst = std::max(worst, std::abs(double(dim.rgb[i]) - double(bright.rgb[i])));
    saturated += fixed.rgb[i] == 255;
  }
  EXPECT_LE(worst, 1.0);
  EXPECT_GT(saturated, 0.5 * static_cast<double>(fixed.rgb.size()));  // what a fixed exposure does
}

// Nothing lit (no light, no ambient): no pixel counts, the exposure stays 1 and the image black.
TEST_F(ExposureGLTest, AFrameWithNothingLitKeepsExposureOne) {
  Material m = shinyMaterial();
  m.emissive = glm::vec3(0.0f);
  Scene scene = facingPlane(m, kPlaneDistance);
  scene.defaultLight = false;
  RenderSettings s = autoExposed(16, 16);
  s.ambient = glm::vec3(0.0f);
  Renderer r(scene, s);
  r.render();
  EXPECT_FLOAT_EQ(r.exposure(), 1.0f);
  for (const auto v : r.readLdr().rgb) ASSERT_EQ(v, 0);
}

// The viewer's eye: `seconds` after a frame, the next goes 1 - exp(-seconds / 0.5 s) of the way
// from the last exposure to the measured one, in stops; a renderer not told to adapt jumps.
TEST_F(ExposureGLTest, TheViewerAdaptsOverTimeInStops) {
  Material m = shinyMaterial();
  m.emissive = glm::vec3(0.0f);
  Scene scene = facingPlane(m, kPlaneDistance);
  scene.lights.push_back({"sun", directionalLight({0.0f, 0.0f, -1.0f}, 1.0f)});
  RenderSettings s = autoExposed(16, 16);
  s.ambient = glm::vec3(0.0f);
  Renderer r(scene, s);
  r.render();
  const double before = r.exposure();
  std::get<DirectionalLight>(scene.lights[0].kind).intensity = 16.0f;  // 4 stops brighter
  r.adaptExposure(Renderer::kAdaptationSeconds);
  r.render();
  const double share = 1.0 - std::exp(-1.0);
  EXPECT_NEAR(std::log2(before / r.exposure()), 4.0 * share, 1e-3);
  r.render();
  EXPECT_NEAR(std::log2(before / r.exposure()), 4.0, 1e-3);
}

}  // namespace
}  // namespace illum::test
