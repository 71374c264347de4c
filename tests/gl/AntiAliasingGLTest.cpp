// --supersample K (docs/lighting.md, "Output"): each pixel the mean of the radiance at its K x K
// sub-pixels' centres. K = 1 is the frame without the resolve; the error against K = 8 falls as K
// grows, on every path; and the mean is a mean (a flat region keeps its value). --edge-filter fxaa
// lowers the edge error against K = 8 and leaves pixels away from edges as they were.
#include "render/Renderer.hpp"
#include "scene/SceneFile.hpp"
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/Models.hpp"
#include "support/Scenes.hpp"

#include <algorithm>
#include <cmath>

namespace illum::test {
namespace {

class AntiAliasingGLTest : public GLTest {};

template <class Image>
double meanAbsolute(const Image& a, const Image& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) sum += std::abs(a.rgb[i] - b.rgb[i]);
  return sum / static_cast<double>(a.rgb.size());
}

bool hasPass(const Renderer& r, const std::string& name) {
  for (const auto& step : r.plan().steps())
    if (step.pass->name() == name) return true;
  return false;
}

TEST_F(AntiAliasingGLTest, TheEdgeErrorFallsAsKGrows) {
  const Scene scene = loadScene(sample("spot_and_sun.gltf"));
  for (const RenderPath path : {RenderPath::Deferred, RenderPath::Forward, RenderPath::Gouraud}) {
    RenderSettings s = exactSettings(96, 64);
    s.path = path;
    s.supersample = 8;
    const HdrImage reference = renderHdr(scene, s);
    ASSERT_EQ(reference.width, 96);
    double previous = 1e30;
    for (const int k : {1, 2, 4}) {
      s.supersample = k;
      const double e = meanAbsolute(renderHdr(scene, s), reference);
      EXPECT_LT(e, 0.75 * previous) << toString(path) << " K = " << k;
      previous = e;
    }
    EXPECT_GT(previous, 0.0) << "K = 4 is not K = 8";
  }
  // K = 1 runs the frame as it always did: no resolve pass, the same image.
  RenderSettings one = exactSettings(96, 64);
  Renderer plain(scene, one);
  EXPECT_FALSE(hasPass(plain, "SupersamplePass"));
  one.supersample = 2;
  Renderer twice(scene, one);
  EXPECT_TRUE(hasPass(twice, "SupersamplePass"));
}

// A plane of one radiance (ambient and emission only) stays that radiance: the resolve divides by
// K^2, it does not sum or drop sub-pixels.
TEST_F(AntiAliasingGLTest, AFlatRegionKeepsItsRadiance) {
  Material flat = shinyMaterial();
  flat.ks = glm::vec3(0.0f);
  Scene scene = facingPlane(flat, kPlaneDistance);
  scene.defaultLight = false;
  RenderSettings s = exactSettings(30, 20);
  s.ambient = glm::vec3(0.5f);
  const HdrImage one = renderHdr(scene, s);
  s.supersample = 3;
  const HdrImage three = renderHdr(scene, s);
  for (std::size_t i = 0; i < one.rgb.size(); ++i) ASSERT_NEAR(three.rgb[i], one.rgb[i], 1e-6) << i;
  EXPECT_GT(one.rgb[0], 0.1f);
}

// FXAA against K = 8 on the sun and spot's silhouettes, the 8-bit images (where the filter runs):
// it must lower the error, where its blur could raise it; it must change the edges only.
TEST_F(AntiAliasingGLTest, TheEdgeFilterLowersTheEdgeErrorAndLeavesFlatPixels) {
  const Scene scene = loadScene(sample("spot_and_sun.gltf"));
  for (const RenderPath path : {RenderPath::Deferred, RenderPath::Forward}) {
    RenderSettings s = exactSettings(96, 64);
    s.path = path;
    s.supersample = 8;
    const LdrImage reference = renderLdr(scene, s);
    s.supersample = 1;
    const LdrImage aliased = renderLdr(scene, s);
    s.edgeFilter = EdgeFilter::Fxaa;
    const LdrImage filtered = renderLdr(scene, s);
    const double before = meanAbsolute(aliased, reference),
                 after = meanAbsolute(filtered, reference);
    // measured: 1.04 -> 0.93 of 255 (a filter blending the wrong side of each edge gives 1.28)
    EXPECT_LT(after, 0.95 * before) << toString(path);
    // A pixel whose 3x3 neighbourhood is one colour has no edge to blend.
    std::size_t flat = 0, changed = 0;
    const auto at = [&](int x, int y, int c) { return aliased.at(x, y)[c]; };
    for (int y = 1; y < 63; ++y)
      for (int x = 1; x < 95; ++x) {
        bool uniform = true;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            for (int c = 0; c < 3; ++c) uniform = uniform && at(x + dx, y + dy, c) == at(x, y, c);
        const bool differs = !std::equal(aliased.at(x, y), aliased.at(x, y) + 3, filtered.at(x, y));
        if (uniform) {
          ++flat;
          EXPECT_FALSE(differs) << x << "," << y;
        }
        changed += differs;
      }
    EXPECT_GT(flat, 1000u);
    EXPECT_GT(changed, 20u) << "the filter found no edge";
  }
  // Only a frame that asks for it runs the pass; a G-buffer view is never filtered.
  RenderSettings s = exactSettings(96, 64);
  s.edgeFilter = EdgeFilter::Fxaa;
  EXPECT_TRUE(hasPass(Renderer(scene, s), "EdgeFilterPass"));
  s.view = View::Normal;
  EXPECT_FALSE(hasPass(Renderer(scene, s), "EdgeFilterPass"));
  s = exactSettings(96, 64);
  EXPECT_FALSE(hasPass(Renderer(scene, s), "EdgeFilterPass"));
}

}  // namespace
}  // namespace illum::test
