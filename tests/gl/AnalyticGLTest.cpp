// GL output against the double-precision reference of LIGHTING.md, pixel by pixel, on a plane facing the
// camera lit by one light of each type, for each shading model, on both per-pixel paths.
#include "render/Renderer.hpp"
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/ImageCompare.hpp"

#include <glm/geometric.hpp>
#include <tuple>

namespace illum::test {
namespace {

constexpr float kDistance = 4.0f;

Light lightOfType(int type) {
  if (type == LIGHT_POINT) {
    PointLight p;
    p.position = {0.8f, 0.5f, -2.5f};
    p.color = {1.0f, 0.9f, 0.8f};
    p.intensity = 3.0f;
    return {"point", p};
  }
  if (type == LIGHT_SPOT) {
    SpotLight s;
    s.position = {0.0f, 0.0f, -1.0f};
    s.direction = glm::normalize(glm::vec3(0.3f, 0.2f, -3.0f));
    s.innerCone = 0.2f;
    s.outerCone = 0.45f;
    s.exponent = 2.0f;
    s.intensity = 8.0f;
    s.range = 6.0f;
    return {"spot", s};
  }
  DirectionalLight d;
  d.direction = glm::normalize(glm::vec3(-0.3f, -0.4f, -1.0f));
  d.intensity = 1.2f;
  return {"directional", d};
}

Material testMaterial() {
  Material m;
  m.kd = glm::vec3(0.6f, 0.5f, 0.4f);
  m.ks = glm::vec3(0.5f);
  m.shininess = 24.0f;
  m.emissive = {0.01f, 0.0f, 0.02f};
  return m;
}

using Param = std::tuple<int, ShadingModel, RenderPath>;

class AnalyticGLTest : public GLTest, public ::testing::WithParamInterface<Param> {};

TEST_P(AnalyticGLTest, MatchesDoublePrecisionReference) {
  const auto [type, model, path] = GetParam();
  Scene scene = facingPlane(testMaterial(), kDistance);
  scene.lights.push_back(lightOfType(type));
  RenderSettings settings;
  settings.width = 96;
  settings.height = 64;
  settings.model = model;
  settings.path = path;
  settings.hdrFormat = GL_RGBA32F;
  Renderer renderer(scene, settings);
  renderer.render();
  const HdrImage gl = renderer.readHdr();
  const HdrImage ref = referenceImage(scene, settings, kDistance);
  ASSERT_TRUE(allFinite(gl));
  // Forward shades in fp32 from fp32 inputs: a few ulps through pow() and the attenuation (measured:
  // 1.4e-5 worst, at the spot cone edge). Deferred
  // reads normal, albedo and shininess from RGBA16F channels (11-bit mantissa, relative 2^-11 = 4.9e-4),
  // and the product of three such roundings stays under 2.5e-3 (measured: 6.5e-4); the floor (1e-3)
  // covers dark pixels.
  // Toon's band edges and its specular step are discontinuous: rounding moves a pixel across a band edge,
  // so toon is judged by the share of pixels beyond tolerance instead (see below).
  const double tolerance = path == RenderPath::Forward ? 5e-5 : 2.5e-3;
  const RelativeError e = relativeError(gl, ref, 1e-3);
  const Difference d = compare(gl, ref, tolerance);
  if (model == ShadingModel::Toon) {
    EXPECT_LE(d.fractionOver, 0.005) << "worst " << e.worst << " at " << e.x << "," << e.y;
  } else {
    EXPECT_LE(e.worst, tolerance) << "at " << e.x << "," << e.y << ": gl " << e.gl << " ref " << e.ref;
  }
  // The image is lit beyond ambient somewhere, so the comparison is not vacuous.
  EXPECT_GT(*std::max_element(ref.rgb.begin(), ref.rgb.end()), 0.2f);
}

std::string name(const ::testing::TestParamInfo<Param>& info) {
  const auto [type, model, path] = info.param;
  const char* types[] = {"Directional", "Point", "Spot"};
  const char* models[] = {"Phong", "BlinnPhong", "Toon"};
  return std::string(types[type]) + models[static_cast<int>(model)] + (path == RenderPath::Forward ? "Forward" : "Deferred");
}

INSTANTIATE_TEST_SUITE_P(AllLightsModelsPaths, AnalyticGLTest,
                         ::testing::Combine(::testing::Values(LIGHT_DIRECTIONAL, LIGHT_POINT, LIGHT_SPOT),
                                            ::testing::Values(ShadingModel::Phong, ShadingModel::BlinnPhong, ShadingModel::Toon),
                                            ::testing::Values(RenderPath::Deferred, RenderPath::Forward)),
                         name);

}  // namespace
}  // namespace illum::test

namespace illum::test {
namespace {

// A node that mirrors the plane (scale x by -1) reverses its winding; the engine must flip the front face
// so the single-sided plane is still drawn, and the normal matrix keeps its normal at +z: the image is
// the unmirrored plane's, which the reference gives.
TEST_F(GLTest, MirroredNodeKeepsFrontFacesAndNormals) {
  Scene scene = facingPlane(testMaterial(), kDistance);
  scene.lights.push_back(lightOfType(LIGHT_POINT));
  scene.instances[0].world = glm::mat4(glm::vec4(-1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 1, 0), glm::vec4(0, 0, 0, 1));
  ASSERT_TRUE(scene.instances[0].mirrored());
  RenderSettings settings;
  settings.width = 64;
  settings.height = 48;
  settings.hdrFormat = GL_RGBA32F;
  for (const RenderPath path : {RenderPath::Deferred, RenderPath::Forward}) {
    settings.path = path;
    Renderer renderer(scene, settings);
    renderer.render();
    const RelativeError e = relativeError(renderer.readHdr(), referenceImage(scene, settings, kDistance), 1e-3);
    EXPECT_LE(e.worst, 2.5e-3) << toString(path) << " at " << e.x << "," << e.y << " gl " << e.gl << " ref " << e.ref;
  }
}

}  // namespace
}  // namespace illum::test
