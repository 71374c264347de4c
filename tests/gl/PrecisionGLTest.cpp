// Geometry and camera at their extremes: far from the origin, extreme near and far planes, an
// infinite far plane, the camera inside an object, the smallest and largest output sizes.
#include "render/Renderer.hpp"
#include "scene/Shapes.hpp"
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/ImageCompare.hpp"
#include "support/Scenes.hpp"
#include "util/Errors.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace illum::test {
namespace {

// The scene, its lights and its camera moved by `offset`: the view is unchanged.
Scene translated(Scene scene, const glm::vec3& offset) {
  const glm::mat4 move = glm::translate(glm::mat4(1.0f), offset);
  for (auto& instance : scene.instances) instance.world = move * instance.world;
  for (auto& light : scene.lights)
    std::visit(
        [&](auto& l) {
          if constexpr (requires { l.position; }) l.position += offset;
        },
        light.kind);
  scene.camera->world = move * scene.camera->world;
  return scene;
}

// World coordinates are 32-bit floats, so a point at distance D from the origin sits within D x
// 2^-24 of where it was put (here the light, at the offset + (0.8, 0.5, -2.5)). The view transform
// is composed in double (Camera::view, Light::pack, GpuScene::draw) and lighting runs in view
// space, so that quantisation is the whole error: the G-buffer holds view-space positions, small
// near the camera. Measured worst relative error against the scene at the origin, both paths:
// 3.7e-4 at 1e4, 6.0e-3 at 1e5, 0.34 at 1e7 (the light moves by up to half a unit): where precision
// runs out.
struct Offset {
  float distance;
  double tolerance;  // worst relative error allowed, floor 1e-3
};

class PrecisionFarFromOriginGLTest : public GLTest, public ::testing::WithParamInterface<Offset> {};

TEST_P(PrecisionFarFromOriginGLTest, MatchesTheSceneAtTheOrigin) {
  const Offset o = GetParam();
  const Scene origin = litPlane(),
              far =
                  translated(origin, glm::vec3(o.distance, 0.5f * o.distance, -0.25f * o.distance));
  for (const RenderPath path : {RenderPath::Deferred, RenderPath::Forward}) {
    RenderSettings s = exactSettings(64, 48);
    s.path = path;
    const HdrImage a = renderHdr(far, s), b = renderHdr(origin, s);
    ASSERT_TRUE(allFinite(a));
    const RelativeError e = relativeError(a, b, 1e-3);
    RecordProperty(std::string(toString(path)) + "_worst", std::to_string(e.worst));
    EXPECT_LE(e.worst, o.tolerance)
        << toString(path) << " at " << e.x << "," << e.y << ": " << e.gl << " vs " << e.ref;
  }
}

INSTANTIATE_TEST_SUITE_P(Offsets, PrecisionFarFromOriginGLTest,
                         ::testing::Values(Offset{1e4f, 1e-3}, Offset{1e5f, 1.5e-2},
                                           Offset{1e7f, 0.5}),
                         [](const auto& info) {
                           return "At" +
                                  std::to_string(static_cast<long long>(info.param.distance));
                         });

class PrecisionGLTest : public GLTest {};

// znear 1e-4 with zfar 1e6 (a depth ratio of 1e10), and no far plane at all: the stored view-space
// position does not go through the depth buffer, so the image still follows the reference; a
// position rebuilt from depth (--positions depth24|depth32) loses what the depth buffer loses.
TEST_F(PrecisionGLTest, ExtremeNearAndFarPlanesKeepTheReference) {
  for (const std::optional<float> zfar : {std::optional<float>(1e6f), std::optional<float>()}) {
    Scene scene = litPlane();
    scene.camera->znear = 1e-4f;
    scene.camera->zfar = zfar;
    RenderSettings s = exactSettings(64, 48);
    const HdrImage ref = referenceImage(scene, s, kPlaneDistance);
    for (const Lighting lighting : {Lighting::Volumes, Lighting::Tiled}) {
      s.lighting = lighting;
      const RelativeError e = relativeError(renderHdr(scene, s), ref, 1e-3);
      EXPECT_LE(e.worst, 2.5e-3) << (zfar ? "zfar 1e6 " : "infinite ") << toString(lighting)
                                 << " at " << e.x << "," << e.y;
    }
    for (const PositionEncoding positions :
         {PositionEncoding::Depth24, PositionEncoding::Depth32}) {
      RenderSettings d = s;
      d.positions = positions;
      const HdrImage gl = renderHdr(scene, d);
      ASSERT_TRUE(allFinite(gl));
      const RelativeError e = relativeError(gl, ref, 1e-3);
      // Rebuilt from depth, the position is as good as the depth buffer at 4 units with znear 1e-4:
      // measured 1.3e-2 for both 24-bit and 32-bit float depth (non-reversed z spends its precision
      // next to the near plane), against 6.7e-4 with the knob tests' znear 0.05.
      EXPECT_LE(e.worst, 3e-2) << toString(positions);
    }
  }
}

// A camera inside a closed single-sided sphere sees through it (its faces all point away) to the
// plane beyond, exactly as without the sphere.
TEST_F(PrecisionGLTest, CameraInsideAnObjectSeesOut) {
  const Scene open = litPlane();
  Scene enclosed = open;
  Primitive ball = makeSphere(12, 24, 0);
  enclosed.meshes.push_back({"ball", {ball}});
  enclosed.instances.push_back(
      {static_cast<int>(enclosed.meshes.size() - 1), glm::scale(glm::mat4(1.0f), glm::vec3(0.5f))});
  for (const RenderPath path : {RenderPath::Deferred, RenderPath::Forward}) {
    RenderSettings s = exactSettings(64, 48);
    s.path = path;
    const RelativeError e = relativeError(renderHdr(enclosed, s), renderHdr(open, s), 1e-3);
    EXPECT_EQ(e.worst, 0.0) << toString(path);
  }
}

// 1x1 renders the centre pixel; the largest texture the context allows renders in one dimension;
// one pixel more is refused with a message that says the limit.
TEST_F(PrecisionGLTest, SmallestAndLargestOutputSizes) {
  const Scene scene = litPlane();
  RenderSettings one = exactSettings(1, 1);
  const RelativeError e =
      relativeError(renderHdr(scene, one), referenceImage(scene, one, kPlaneDistance), 1e-3);
  EXPECT_LE(e.worst, 2.5e-3);
  GLint max = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
  RenderSettings wide = exactSettings(max, 1);
  EXPECT_TRUE(allFinite(renderHdr(scene, wide)));
  wide.width = max + 1;
  try {
    Renderer r(scene, wide);
    FAIL() << "a " << wide.width << "-pixel-wide frame was accepted";
  } catch (const UsageError& error) {
    EXPECT_NE(std::string(error.what()).find(std::to_string(max)), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace illum::test
