// The three deferred lighting techniques read the same G-buffer and call the same shade(): they differ
// only in which lights each pixel sums and in what order, so their HDR images agree to float rounding.
#include "scene/SceneFile.hpp"
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/Models.hpp"

namespace illum::test {
namespace {

class LightingTechniquesGLTest : public GLTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(LightingTechniquesGLTest, VolumesFullscreenAndTilesAgree) {
  Scene scene = loadScene(sample(GetParam()));
  RenderSettings settings = exactSettings(160, 96);
  settings.lighting = Lighting::Volumes;
  const HdrImage volumes = renderHdr(scene, settings);
  for (const Lighting technique : {Lighting::Fullscreen, Lighting::Tiled, Lighting::Auto}) {
    settings.lighting = technique;
    // fp32 sums of up to a few hundred terms in another order: relative 1e-5 (measured: a few 1e-7);
    // a light cut off by its volume or missing from a tile would be off by its whole contribution.
    const RelativeError e = relativeError(renderHdr(scene, settings), volumes, 1e-3);
    EXPECT_LE(e.worst, 1e-5) << toString(technique) << " at " << e.x << "," << e.y << ": " << e.gl << " vs " << e.ref;
  }
}

INSTANTIATE_TEST_SUITE_P(Samples, LightingTechniquesGLTest,
                         ::testing::Values("many_lights.scene.json", "spots.scene.json", "sun.scene.json", "spot_and_sun.gltf"),
                         [](const auto& info) {
                           std::string n = info.param;
                           return n.substr(0, n.find('.'));
                         });

}  // namespace
}  // namespace illum::test
