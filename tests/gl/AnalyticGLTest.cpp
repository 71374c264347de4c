// GL output against the double-precision reference of docs/lighting.md, pixel by pixel, on a plane
// facing the camera lit by one light of each type, for each shading model, on both per-pixel paths.
#include "gpu/SrgbDecode.hpp"
#include "image/Srgb.hpp"
#include "render/Renderer.hpp"
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/ImageCompare.hpp"
#include "support/Scenes.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <tuple>

namespace illum::test {
namespace {

// Deferred and forward images of `scene` both match the reference of `plane` (2.5e-3: see below).
void expectBothPathsMatch(const Scene& scene, RenderSettings settings, const PlaneGeometry& plane) {
  for (const RenderPath path : {RenderPath::Deferred, RenderPath::Forward}) {
    settings.path = path;
    const RelativeError e =
        relativeError(renderHdr(scene, settings), referenceImage(scene, settings, plane), 1e-3);
    EXPECT_LE(e.worst, referenceTolerance(path))
        << toString(path) << " at " << e.x << "," << e.y << " gl " << e.gl << " ref " << e.ref;
  }
}

const PlaneGeometry kFacing{glm::dvec3(0, 0, -kPlaneDistance), glm::dvec3(0, 0, 1)};

using Param = std::tuple<int, ShadingModel, RenderPath>;

class AnalyticGLTest : public GLTest, public ::testing::WithParamInterface<Param> {};

TEST_P(AnalyticGLTest, MatchesDoublePrecisionReference) {
  const auto [type, model, path] = GetParam();
  Scene scene = facingPlane(glowingMaterial(), kPlaneDistance);
  scene.lights.push_back(standardLight(type));
  RenderSettings settings = exactSettings(96, 64);
  settings.model = model;
  settings.path = path;
  const HdrImage gl = renderHdr(scene, settings);
  const HdrImage ref = referenceImage(scene, settings, kPlaneDistance);
  ASSERT_TRUE(allFinite(gl));
  // Forward shades in fp32 from fp32 inputs: a few ulps through pow() and the attenuation
  // (measured: 1.4e-5 worst, at the spot cone edge). Deferred reads normal, albedo and shininess
  // from RGBA16F channels (11-bit mantissa, relative 2^-11 = 4.9e-4), and the product of three such
  // roundings stays under 2.5e-3 (measured: 6.5e-4); the floor (1e-3) covers dark pixels. Toon's
  // band edges and its specular step are discontinuous: rounding moves a pixel across a band edge,
  // so toon is judged by the share of pixels beyond tolerance instead (see below).
  const double tolerance = referenceTolerance(path);
  const RelativeError e = relativeError(gl, ref, 1e-3);
  const Difference d = compare(gl, ref, tolerance);
  if (model == ShadingModel::Toon) {
    EXPECT_LE(d.fractionOver, 0.005) << "worst " << e.worst << " at " << e.x << "," << e.y;
  } else {
    EXPECT_LE(e.worst, tolerance) << "at " << e.x << "," << e.y << ": gl " << e.gl << " ref "
                                  << e.ref;
  }
  // The image is lit beyond ambient somewhere, so the comparison is not vacuous.
  EXPECT_GT(*std::max_element(ref.rgb.begin(), ref.rgb.end()), 0.2f);
}

std::string name(const ::testing::TestParamInfo<Param>& info) {
  const auto [type, model, path] = info.param;
  const char* types[] = {"Directional", "Point", "Spot"};
  const char* models[] = {"Phong", "BlinnPhong", "Toon", "Pbr"};
  return std::string(types[type]) + models[static_cast<int>(model)] +
         (path == RenderPath::Forward ? "Forward" : "Deferred");
}

INSTANTIATE_TEST_SUITE_P(
    AllLightsModelsPaths, AnalyticGLTest,
    ::testing::Combine(::testing::Values(LIGHT_DIRECTIONAL, LIGHT_POINT, LIGHT_SPOT),
                       ::testing::Values(ShadingModel::Phong, ShadingModel::BlinnPhong,
                                         ShadingModel::Toon, ShadingModel::Pbr),
                       ::testing::Values(RenderPath::Deferred, RenderPath::Forward)),
    name);

class AnalyticPlaneGLTest : public GLTest {};

// The glTF default material (white, metallic 1, roughness 1: pbr with F = 1, D = 1/pi) lit along
// the view axis, computed by hand: v = l = n at the centre pixel, so Vis = 0.5/(1 + 1) and
// f (n·l) = D Vis = 1/(4 pi); ambient 0.03 x rho_a = 0.03. It was a white silhouette under Phong.
TEST_F(AnalyticPlaneGLTest, TheDefaultMaterialIsPbrAsComputedByHand) {
  Scene scene = facingPlane(Material{}, kPlaneDistance);
  scene.lights.push_back({"along the view", directionalLight(glm::vec3(0, 0, -1), 2.0f)});
  const double expected = 2.0 / (4.0 * 3.14159265358979323846) + 0.03;
  RenderSettings settings = exactSettings(33, 33);
  for (const RenderPath path : {RenderPath::Forward, RenderPath::Deferred})
    for (const Lighting lighting :
         {Lighting::Volumes, Lighting::Fullscreen, Lighting::Tiled, Lighting::Clustered}) {
      settings.path = path;
      settings.lighting = lighting;
      const HdrImage gl = renderHdr(scene, settings);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(gl.at(16, 16)[c], expected, expected * referenceTolerance(path))
            << toString(path) << " " << toString(lighting);
      if (path == RenderPath::Forward) break;  // one forward technique
    }
}

// A node that mirrors the plane (scale x by -1) reverses its winding; the engine must flip the
// front face so the single-sided plane is still drawn, and the normal matrix keeps its normal at
// +z: the image is the unmirrored plane's, which the reference gives.
TEST_F(AnalyticPlaneGLTest, MirroredNodeKeepsFrontFacesAndNormals) {
  Scene scene = litPlane(glowingMaterial());
  scene.instances[0].world = glm::mat4(glm::vec4(-1, 0, 0, 0), glm::vec4(0, 1, 0, 0),
                                       glm::vec4(0, 0, 1, 0), glm::vec4(0, 0, 0, 1));
  ASSERT_TRUE(scene.instances[0].mirrored());
  expectBothPathsMatch(scene, exactSettings(64, 48), kFacing);
}

// A tilted plane under a non-uniform node scale: its normal must go through the normal matrix
// (inverse transpose), not the model-view matrix, or the lighting tilts the wrong way.
TEST_F(AnalyticPlaneGLTest, NonUniformScaleUsesTheNormalMatrix) {
  const glm::dvec3 modelNormal = glm::normalize(glm::dvec3(1.0, 0.0, 1.0));
  const glm::dvec3 scale(1.0, 1.0, 0.25);
  const glm::dvec3 worldPoint(0.0, 0.0, -4.0);
  // Model-space plane through worldPoint / scale with normal modelNormal; world normal = M^-T n.
  Scene scene = facingPlane(glowingMaterial(), kPlaneDistance);
  Primitive& prim = scene.meshes[0].primitives[0];
  const glm::dvec3 centre = worldPoint / scale;
  const glm::dvec3 u = glm::normalize(glm::cross(modelNormal, glm::dvec3(0, 1, 0))),
                   v = glm::cross(modelNormal, u);
  const double h = 200.0;
  for (int i = 0; i < 4; ++i) {
    const double a = (i == 1 || i == 2) ? h : -h, b = i >= 2 ? h : -h;
    prim.vertices[i] = {glm::vec3(centre + a * u + b * v), glm::vec3(modelNormal), glm::vec2(0.0f)};
  }
  prim.bounds = Bounds{};
  for (const auto& vert : prim.vertices) prim.bounds.add(vert.position);
  // which winding faces the camera is not what this test is about
  scene.materials[0].doubleSided = true;
  scene.instances[0].world = glm::mat4(glm::scale(glm::dmat4(1.0), scale));
  scene.lights.push_back(standardLight(LIGHT_POINT));
  expectBothPathsMatch(scene, exactSettings(64, 48),
                       {worldPoint, glm::normalize(modelNormal / scale)});
}

// Negative and non-uniform at once, single-sided: scale (-1, 2, 0.5) mirrors the winding (the front
// face must flip or the plane is culled) and moves the plane to z = -2; its normal, through the
// inverse transpose diag(-1, 1/2, 2), stays +z.
TEST_F(AnalyticPlaneGLTest, NegativeNonUniformScaleKeepsWindingAndNormals) {
  Scene scene = litPlane(glowingMaterial());
  scene.instances[0].world = glm::mat4(glm::scale(glm::dmat4(1.0), glm::dvec3(-1.0, 2.0, 0.5)));
  ASSERT_TRUE(scene.instances[0].mirrored());
  expectBothPathsMatch(scene, exactSettings(64, 48), {glm::dvec3(0, 0, -2), glm::dvec3(0, 0, 1)});
}

// Thousands of lights in one storage buffer, no uniform-array cap: 3000 directional lights of
// intensity 1/3000 light the plane exactly as one light of intensity 1 does, on both paths.
TEST_F(AnalyticPlaneGLTest, ThousandsOfLightsAddUpLikeOne) {
  Scene one = facingPlane(glowingMaterial(), kPlaneDistance), many = one;
  DirectionalLight d;
  d.direction = glm::normalize(glm::vec3(-0.3f, -0.4f, -1.0f));
  one.lights.push_back({"one", d});
  d.intensity = 1.0f / 3000.0f;
  for (int i = 0; i < 3000; ++i) many.lights.push_back({"many", d});
  RenderSettings settings = exactSettings(48, 32);
  for (const RenderPath path : {RenderPath::Deferred, RenderPath::Forward}) {
    settings.path = path;
    // fp32 sums of 3000 terms: at worst 3000 x 6e-8 = 1.8e-4 relative (measured 4.7e-5 and 7.7e-5).
    EXPECT_LE(relativeError(renderHdr(many, settings), renderHdr(one, settings), 1e-3).worst, 2e-4)
        << toString(path);
  }
}

// The HDR accumulation target's precision: each format against the reference, with the tolerance
// its mantissa allows (RGBA32F: the G-buffer's 2.5e-3 dominates; RGBA16F: + 2^-11; R11G11B10F: blue
// keeps 5 mantissa bits, and the ambient write and the light's blend each round by up to 2^-6: 5e-2
// with the dim pixels near the floor, measured 4.1%).
TEST_F(AnalyticPlaneGLTest, HdrFormatsKeepTheirPrecision) {
  Scene scene = litPlane(glowingMaterial());
  for (const auto& [format, tolerance] :
       {std::pair{GL_RGBA32F, 2.5e-3}, {GL_RGBA16F, 3e-3}, {GL_R11F_G11F_B10F, 5e-2}})
    for (const Lighting lighting : {Lighting::Volumes, Lighting::Tiled, Lighting::Clustered}) {
      RenderSettings settings = exactSettings(64, 48);
      settings.hdrFormat = format;
      settings.lighting = lighting;
      const RelativeError e = relativeError(renderHdr(scene, settings),
                                            referenceImage(scene, settings, kPlaneDistance), 1e-3);
      EXPECT_LE(e.worst, tolerance)
          << hdrFormatName(format) << " " << toString(lighting) << " at " << e.x << "," << e.y;
    }
}

// An orthographic camera (glTF's ymag, the width from the aspect ratio): parallel rays, the same
// local model; the screen-tile techniques, whose tile frusta meet at an eye, give way to volumes.
TEST_F(AnalyticPlaneGLTest, OrthographicCameraMatchesTheReference) {
  Scene scene = facingPlane(shinyMaterial(), kPlaneDistance);
  scene.camera->ymag = 1.5f;
  for (const int type : {LIGHT_POINT, LIGHT_SPOT, LIGHT_DIRECTIONAL})
    scene.lights.push_back(standardLight(type));
  RenderSettings settings = exactSettings(64, 48);
  const HdrImage ref = referenceImage(scene, settings, kFacing);
  for (const Lighting lighting : {Lighting::Volumes, Lighting::Fullscreen, Lighting::Tiled}) {
    settings.lighting = lighting;
    const RelativeError e = relativeError(renderHdr(scene, settings), ref, 1e-3);
    EXPECT_LE(e.worst, referenceTolerance(RenderPath::Deferred))
        << toString(lighting) << " at " << e.x << "," << e.y;
  }
  settings.path = RenderPath::Forward;
  EXPECT_LE(relativeError(renderHdr(scene, settings), ref, 1e-3).worst,
            referenceTolerance(RenderPath::Forward));
  // Not vacuous: the perspective image of the same scene differs.
  scene.camera->ymag.reset();
  EXPECT_GT(relativeError(renderHdr(scene, settings), ref, 1e-3).worst, 0.05);
}

// Base colour and emissive textures are sRGB: an 8-bit 188 decodes to linear 0.5029 before shading.
// sRGB texels decode with the exact curve, to 1e-3 relative (docs/lighting.md), dark ones too:
// llvmpipe's own decode is up to 2.5% off there, so where the probe finds a GPU's inexact the
// texture is decoded on the CPU. Forward shades in fp32 (the decode's error alone); deferred adds
// the G-buffer's half-float rounding.
TEST_F(AnalyticPlaneGLTest, TexturesAreDecodedFromSrgb) {
  Material m;
  m.baseColorTexture.texture = 0;
  m.emissiveTexture.texture = 0;
  m.emissive = glm::vec3(1.0f);
  m.ks = glm::vec3(0.0f);
  RenderSettings settings = exactSettings(32, 24);
  settings.ambient = glm::vec3(1.0f);
  double gpuWorst = 0.0;  // the GPU's own decode, for the probe's verdict
  for (const int byte : {1, 2, 4, 10, 11, 40, 188, 255}) {
    Scene scene = facingPlane(m, kPlaneDistance);
    scene.defaultLight = false;
    scene.meshes[0].primitives[0].hasTexcoords = true;
    scene.textures.push_back({"grey", 4, 4,
                              std::make_shared<const std::vector<std::uint8_t>>(
                                  4 * 4 * 4, static_cast<std::uint8_t>(byte)),
                              0, 0, 0, 0});
    const double linear = srgbToLinear(byte / 255.0);
    for (const RenderPath path : {RenderPath::Forward, RenderPath::Deferred}) {
      settings.path = path;
      settings.gpuSrgbDecode = false;
      // emissive (1 x texture) + ambient (rho_a = rho = texture, La = 1): twice the linear value
      const double tolerance = path == RenderPath::Forward ? 1e-3 : 2e-3;
      EXPECT_NEAR(renderHdr(scene, settings).at(16, 12)[0], 2.0 * linear, 2.0 * linear * tolerance)
          << toString(path) << " byte " << byte;
    }
    settings.path = RenderPath::Forward;
    settings.gpuSrgbDecode = true;
    gpuWorst = std::max(gpuWorst,
                        std::abs(renderHdr(scene, settings).at(16, 12)[0] / (2.0 * linear) - 1.0));
  }
  EXPECT_EQ(gpuDecodesSrgbExactly(), gpuWorst <= 1e-3) << "the GPU's decode is off by " << gpuWorst;
}

}  // namespace
}  // namespace illum::test
