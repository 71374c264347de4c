// The G-buffer's knobs: a layout derived from the scene renders exactly what the full layout
// renders, and every normal and position encoding stays within the error its precision allows.
#include "scene/SceneFile.hpp"
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/ImageCompare.hpp"
#include "support/Models.hpp"
#include "support/Scenes.hpp"

namespace illum::test {
namespace {

class GBufferLayoutGLTest : public GLTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(GBufferLayoutGLTest, DerivedLayoutRendersWhatTheFullOneDoes) {
  const Scene scene = loadScene(sample(GetParam()));
  RenderSettings settings = exactSettings(128, 80);
  const HdrImage derived = renderHdr(scene, settings);
  settings.fullGBuffer = true;
  const HdrImage full = renderHdr(scene, settings);
  // A left-out channel holds what every material has (no specular, rho_a = rho_d, no emission): the
  // same half-float values the full layout stores, so the images are identical.
  EXPECT_EQ(compare(derived, full, 0.0).maxAbs, 0.0);
  EXPECT_LT(
      GBufferLayout::make(settings.normals, settings.positions, FrameNeeds::of(scene))
          .bytesPerPixel(),
      GBufferLayout::make(settings.normals, settings.positions, FrameNeeds::all()).bytesPerPixel());
}

INSTANTIATE_TEST_SUITE_P(Samples, GBufferLayoutGLTest,
                         ::testing::Values("spot_and_sun.gltf", "spots.scene.json",
                                           "tp3.scene.json"),
                         [](const auto& info) {
                           std::string n = info.param;
                           return n.substr(0, n.find('.'));
                         });

class GBufferLayoutPrecisionGLTest : public GLTest {};

TEST_F(GBufferLayoutPrecisionGLTest, EachEncodingWithinItsBound) {
  const Scene scene = litPlane();
  struct Case {
    NormalEncoding normals;
    PositionEncoding positions;
    double bound;
  };
  // RGBA16F normals and RGBA32F positions: the default (2.5e-3, see AnalyticGLTest;
  // measured 6.5e-4). 8-bit normals move n·l by up to 1/255 and pow(r·e, 24) amplifies it
  // (measured 2.7e-2); 2 x 16-bit octahedral is as fine as half floats (6.8e-4); half-float
  // positions round p by 2^-11 of a 4-unit distance (1.9e-3); depth rebuilt through the inverse
  // projection at 4 units from a 0.05 near plane keeps enough bits in 24-bit fixed point and 32-bit
  // float (6.7e-4, 6.4e-4). Far from the camera the depth formats lose precision fast: the bench
  // measures it on a scene.
  const Case cases[] = {
      {NormalEncoding::Rgba16f, PositionEncoding::Rgba32f, 2.5e-3},
      {NormalEncoding::Rgba32f, PositionEncoding::Rgba32f, 2.5e-3},
      {NormalEncoding::Octahedral16, PositionEncoding::Rgba32f, 2.5e-3},
      {NormalEncoding::Rgba8, PositionEncoding::Rgba32f, 4e-2},
      {NormalEncoding::Rgba16f, PositionEncoding::Rgba16f, 4e-3},
      {NormalEncoding::Rgba16f, PositionEncoding::Depth32, 2.5e-3},
      {NormalEncoding::Rgba16f, PositionEncoding::Depth24, 2.5e-3},
  };
  for (const Case& c : cases) {
    RenderSettings settings = exactSettings(96, 64);
    settings.normals = c.normals;
    settings.positions = c.positions;
    for (const Lighting lighting : {Lighting::Volumes, Lighting::Tiled, Lighting::Fullscreen}) {
      settings.lighting = lighting;
      const RelativeError e = relativeError(renderHdr(scene, settings),
                                            referenceImage(scene, settings, kPlaneDistance), 1e-3);
      EXPECT_LE(e.worst, c.bound) << toString(c.normals) << " " << toString(c.positions) << " "
                                  << toString(lighting) << " at " << e.x << "," << e.y;
    }
  }
}

}  // namespace
}  // namespace illum::test
