// The four deferred lighting techniques read the same G-buffer and call the same shade(): they
// differ only in which lights each pixel sums and in what order, so their HDR images agree to float
// rounding. The forward path is the reference they all answer to: it sums every light per fragment,
// from fp32 inputs instead of the G-buffer's. Auto is none of them: it picks one
// (lightingFor).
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

class LightingTechniquesGLTest : public GLTest,
                                 public ::testing::WithParamInterface<const char*> {};
class LightingTechniquesCullingGLTest : public GLTest {};

TEST_P(LightingTechniquesGLTest, VolumesFullscreenAndTilesAgree) {
  Scene scene = loadScene(sample(GetParam()));
  RenderSettings settings = exactSettings(160, 96);
  settings.lighting = Lighting::Volumes;
  const HdrImage volumes = renderHdr(scene, settings);
  EXPECT_GT(*std::max_element(volumes.rgb.begin(), volumes.rgb.end()), 0.1f);  // lit, not all black
  for (const Lighting technique : {Lighting::Fullscreen, Lighting::Tiled, Lighting::Clustered}) {
    settings.lighting = technique;
    // fp32 sums of up to a few hundred terms in another order: relative 1e-5 (measured: a few
    // 1e-7); a light cut off by its volume or missing from a tile would be off by its whole
    // contribution.
    const RelativeError e = relativeError(renderHdr(scene, settings), volumes, 1e-3);
    EXPECT_LE(e.worst, 1e-5) << toString(technique) << " at " << e.x << "," << e.y << ": " << e.gl
                             << " vs " << e.ref;
  }
}

// Against the forward image, with fp32 normals (positions are fp32 by default) so that the
// G-buffer's only rounding is its half-float material channels: the 2.5e-3 of AnalyticGLTest for
// the deferred path against the double-precision reference. A technique that lost a light, or lit a
// pixel twice, would be off by that light's whole share.
TEST_P(LightingTechniquesGLTest, EachTechniqueMatchesTheForwardPath) {
  Scene scene = loadScene(sample(GetParam()));
  RenderSettings settings = exactSettings(160, 96);
  settings.normals = NormalEncoding::Rgba32f;
  settings.path = RenderPath::Forward;
  const HdrImage forward = renderHdr(scene, settings);
  settings.path = RenderPath::Deferred;
  for (const Lighting technique :
       {Lighting::Volumes, Lighting::Fullscreen, Lighting::Tiled, Lighting::Clustered}) {
    settings.lighting = technique;
    const RelativeError e = relativeError(renderHdr(scene, settings), forward, 1e-3);
    RecordProperty(std::string(toString(technique)) + "_worst", std::to_string(e.worst));
    EXPECT_LE(e.worst, 2.5e-3) << toString(technique) << " at " << e.x << "," << e.y << ": " << e.gl
                               << " vs " << e.ref;
  }
}

// Thin poles before a far wall, lights between them: every tile and cluster spans a depth
// discontinuity, where a loose culling test lists too much and a wrong one drops a light. Every
// technique must give the fullscreen loop's image (which culls nothing), and reach the same pairs.
TEST_F(LightingTechniquesCullingGLTest, DepthDiscontinuitiesDropNoLight) {
  const Scene scene = polesBeforeAWall();
  RenderSettings settings = exactSettings(200, 120);
  settings.lighting = Lighting::Fullscreen;
  const HdrImage fullscreen = renderHdr(scene, settings);
  settings.view = View::LightCount;
  const HdrImage reached = renderHdr(scene, settings);
  for (const Lighting technique : {Lighting::Volumes, Lighting::Tiled, Lighting::Clustered}) {
    SCOPED_TRACE(toString(technique));
    settings.lighting = technique;
    settings.view = View::Final;
    const RelativeError e = relativeError(renderHdr(scene, settings), fullscreen, 1e-3);
    EXPECT_LE(e.worst, 1e-5) << " at " << e.x << "," << e.y << ": " << e.gl << " vs " << e.ref;
    settings.view = View::LightCount;
    const HdrImage counts = renderHdr(scene, settings);
    double listed = 0.0, lit = 0.0, full = 0.0;
    int short_ = 0;  // pixels where fewer lights reach than do
    for (std::size_t i = 0; i < counts.rgb.size(); i += 3) {
      short_ += counts.rgb[i + 1] != reached.rgb[i + 1];
      listed += counts.rgb[i], lit += counts.rgb[i + 1], full += reached.rgb[i];
    }
    EXPECT_EQ(short_, 0);
    EXPECT_GT(lit, 0.0);
    EXPECT_LT(listed, full / 2);  // and culls: a list of every light would pass the rest
  }
}

// The tiled pass shades pixels in 2 x 4 blocks and tiles of 16: at these sizes the last column and
// row are blocks and tiles cut by the image's edge. Every pixel there must still be shaded from its
// own surface and sub-tile, and none written outside: the fullscreen loop's image, pixel for pixel.
TEST_F(LightingTechniquesCullingGLTest, OddSizesShadeTheCutBlocks) {
  const Scene scene = loadScene(sample("many_lights.scene.json"));
  for (const auto& [width, height] : {std::pair{161, 97}, std::pair{33, 17}}) {
    RenderSettings settings = exactSettings(width, height);
    settings.lighting = Lighting::Fullscreen;
    const HdrImage fullscreen = renderHdr(scene, settings);
    settings.lighting = Lighting::Tiled;
    const HdrImage tiled = renderHdr(scene, settings);
    ASSERT_EQ(tiled.rgb.size(), fullscreen.rgb.size());
    const RelativeError e = relativeError(tiled, fullscreen, 1e-3);
    EXPECT_LE(e.worst, 1e-5) << width << "x" << height << " at " << e.x << "," << e.y << ": "
                             << e.gl << " vs " << e.ref;
  }
}

// More lights over one screen tile than its bins hold (1100 long-range lights over a 32 x 24 image,
// past the tiles' 1024 and, at 16 slices each, the clusters' 4096): the full tile shades every
// light, and the image is still the fullscreen loop's.
TEST_F(LightingTechniquesCullingGLTest, FullBinsShadeEveryLight) {
  Scene scene = facingPlane(shinyMaterial(), kPlaneDistance);
  for (int i = 0; i < 1100; ++i) {
    const float t = static_cast<float>(i);
    scene.lights.push_back(
        {"point", pointLight({std::sin(t), std::cos(t * 1.3f), -0.5f - 0.002f * t}, 1e-3f, 50.0f)});
  }
  RenderSettings settings = exactSettings(32, 24);
  settings.lighting = Lighting::Fullscreen;
  const HdrImage fullscreen = renderHdr(scene, settings);
  for (const Lighting technique : {Lighting::Tiled, Lighting::Clustered}) {
    settings.lighting = technique;
    const RelativeError e = relativeError(renderHdr(scene, settings), fullscreen, 1e-3);
    EXPECT_LE(e.worst, 1e-5) << toString(technique) << " at " << e.x << "," << e.y << ": " << e.gl
                             << " vs " << e.ref;
  }
}

INSTANTIATE_TEST_SUITE_P(Samples, LightingTechniquesGLTest,
                         ::testing::Values("many_lights.scene.json", "spots.scene.json",
                                           "sun.scene.json", "spot_and_sun.gltf"),
                         [](const auto& info) {
                           std::string n = info.param;
                           return n.substr(0, n.find('.'));
                         });

class LightingTechniquesAutoGLTest : public GLTest {};

// A frame with Auto runs the pass of the technique it picked, counting point and spot lights only
// (a directional light has no volume to bound it).
TEST_F(LightingTechniquesAutoGLTest, AFrameRunsThePickedTechnique) {
  constexpr std::size_t k = kLlvmpipeCrossovers.tiledFrom;
  struct Case {
    std::size_t points, spots, directionals;
    Lighting picked;
    std::vector<std::string> passes;
  };
  const std::vector<std::string> volumes{"GBufferPass", "LightingPass", "ToneMapPass"},
      tiled{"GBufferPass", "LightBinPass", "TiledLightingPass", "ToneMapPass"};
  const Case cases[] = {{0, 0, 1, Lighting::Volumes, volumes},
                        {k - 1, 0, 8, Lighting::Volumes, volumes},
                        {k - 2, 1, 0, Lighting::Volumes, volumes},
                        {k - 1, 1, 0, Lighting::Tiled, tiled},
                        {k, 0, 0, Lighting::Tiled, tiled}};
  for (const Case& c : cases) {
    Scene scene = facingPlane(shinyMaterial(), kPlaneDistance);
    for (std::size_t i = 0; i < c.points; ++i)
      scene.lights.push_back(
          {"point", pointLight({0.01f * static_cast<float>(i) - 0.5f, 0.3f, -3.0f}, 0.01f)});
    for (std::size_t i = 0; i < c.spots; ++i) {
      SpotLight s;
      s.position = {0.0f, 0.0f, -1.0f};
      s.direction = {0.0f, 0.0f, -1.0f};
      scene.lights.push_back({"spot", s});
    }
    for (std::size_t i = 0; i < c.directionals; ++i)
      scene.lights.push_back({"directional", DirectionalLight{}});
    RenderSettings settings = exactSettings(32, 24);
    ASSERT_EQ(settings.lighting, Lighting::Auto);  // the default
    Renderer renderer(scene, settings);
    renderer.setPassTiming(Renderer::PassClock::Finish);
    renderer.render();
    SCOPED_TRACE(testing::Message() << c.points << " points, " << c.spots << " spots, "
                                    << c.directionals << " directional");
    EXPECT_EQ(renderer.lighting(), c.picked) << toString(renderer.lighting());
    std::vector<std::string> passes;
    for (const auto& t : renderer.passTimes()) passes.push_back(t.pass);
    EXPECT_EQ(passes, c.passes);
  }
}

}  // namespace
}  // namespace illum::test
