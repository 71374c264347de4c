// Shading parameters at their extremes, each on every per-pixel path (forward, and deferred with
// volumes, tiles and the fullscreen loop): the HDR image stays finite and matches the
// double-precision reference of docs/lighting.md, or, where the light cannot reach, equals the
// scene without that light.
#include "render/Renderer.hpp"
#include "scene/SceneFile.hpp"
#include "scene/Shapes.hpp"
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/Hostile.hpp"
#include "support/ImageCompare.hpp"
#include "support/Models.hpp"
#include "support/Scenes.hpp"

#include <array>
#include <cstring>
#include <glm/geometric.hpp>
#include <limits>

namespace illum::test {
namespace {

struct Path {
  const char* name;
  RenderPath path;
  Lighting lighting;
};
constexpr Path kPaths[] = {{"forward", RenderPath::Forward, Lighting::Auto},
                           {"volumes", RenderPath::Deferred, Lighting::Volumes},
                           {"tiled", RenderPath::Deferred, Lighting::Tiled},
                           {"clustered", RenderPath::Deferred, Lighting::Clustered},
                           {"fullscreen", RenderPath::Deferred, Lighting::Fullscreen}};

RenderSettings on(const Path& p, RenderSettings s) {
  s.path = p.path;
  s.lighting = p.lighting;
  return s;
}

// Every path matches the reference: forward to fp32 rounding, deferred to the G-buffer's half
// floats (the bounds of AnalyticGLTest, 5e-5 and 2.5e-3). An ill-conditioned case widens the
// forward bound by its condition number: x^s turns a relative error e of x into s·e, a spot with
// inner = outer scales cos by 1/max(1e-3, 0) = 1000, a light grazing the surface divides by a small
// n·l.
void expectMatchesReference(const Scene& scene, const RenderSettings& settings,
                            double forwardTolerance = 5e-5) {
  constexpr double floor = 1e-3;  // the radiance under which errors count as absolute
  const HdrImage ref = referenceImage(scene, settings, kPlaneDistance);
  ASSERT_TRUE(allFinite(ref));
  for (const Path& p : kPaths) {
    const HdrImage gl = renderHdr(scene, on(p, settings));
    ASSERT_TRUE(allFinite(gl)) << p.name;
    const RelativeError e = relativeError(gl, ref, floor);
    EXPECT_LE(e.worst, p.path == RenderPath::Forward ? forwardTolerance : 2.5e-3)
        << p.name << " at " << e.x << "," << e.y << ": gl " << e.gl << " ref " << e.ref;
  }
}

// Every path renders `scene` exactly as `twin` (the same scene, well conditioned) to fp32 rounding.
void expectSameAs(const Scene& scene, const Scene& twin, const RenderSettings& settings) {
  for (const Path& p : kPaths) {
    const HdrImage a = renderHdr(scene, on(p, settings)), b = renderHdr(twin, on(p, settings));
    ASSERT_TRUE(allFinite(a)) << p.name;
    const RelativeError e = relativeError(a, b, 1e-3);
    EXPECT_LE(e.worst, 1e-6) << p.name << " at " << e.x << "," << e.y << ": " << e.gl << " vs "
                             << e.ref;
  }
}

Scene plane(const Material& m, std::vector<Light> lights) {
  Scene scene = facingPlane(m, kPlaneDistance);
  scene.lights = std::move(lights);
  return scene;
}

const RenderSettings kSettings = exactSettings(64, 48);

class ShadingExtremesGLTest : public GLTest {};

TEST_F(ShadingExtremesGLTest, ShininessOneAndTenThousand) {
  for (const float s : {1.0f, 10000.0f})
    for (const ShadingModel model : {ShadingModel::Phong, ShadingModel::BlinnPhong}) {
      Material m = shinyMaterial();
      m.shininess = s;
      m.model = model;
      SCOPED_TRACE(testing::Message() << "shininess " << s << " " << toString(model));
      // A light near the mirror direction, so that s = 10000 still leaves a visible highlight; fp32
      // pow at s = 10000: measured 3.1e-4.
      expectMatchesReference(plane(m, {{"p", pointLight({0.05f, 0.0f, -2.0f}, 3.0f)}}), kSettings,
                             s > 1.0f ? 1e-3 : 5e-5);
    }
}

TEST_F(ShadingExtremesGLTest, ShininessZeroOrNegativeIsClampedToOne) {
  Material one = shinyMaterial();
  one.shininess = 1.0f;
  const Scene twin = plane(one, {{"p", pointLight({0.3f, 0.2f, -2.0f}, 3.0f)}});
  for (const float s : {0.0f, -5.0f, -std::numeric_limits<float>::infinity()}) {
    Material m = shinyMaterial();
    m.shininess = s;
    SCOPED_TRACE(testing::Message() << "shininess " << s);
    expectSameAs(plane(m, twin.lights), twin, kSettings);
  }
}

// n·l = 0 (light along the surface) and n·l < 0 (light from behind, where l = -e at the centre, so
// l + e = 0 and h has no direction): no diffuse and no specular leak, only emission and ambient.
TEST_F(ShadingExtremesGLTest, GrazingAndBackLightAddNothing) {
  const Scene dark = plane(shinyMaterial(), {});
  for (const glm::vec3 direction : {glm::vec3(1, 0, 0), glm::vec3(0, 0, 1)}) {
    for (const ShadingModel model :
         {ShadingModel::Phong, ShadingModel::BlinnPhong, ShadingModel::Toon}) {
      Material m = shinyMaterial();
      m.model = model;
      SCOPED_TRACE(testing::Message()
                   << "direction " << direction.x << "," << direction.z << " " << toString(model));
      Scene lit = plane(m, {{"d", directionalLight(direction, 2.0f)}});
      Scene twin = dark;
      twin.materials[0] = m;
      expectSameAs(lit, twin, kSettings);
    }
  }
}

// A point light on the surface (d -> 0, the attenuation at its 1/max(d^2, 1e-8) bound) and one a
// hair above it: finite, and right wherever the pixel is not the light's own.
TEST_F(ShadingExtremesGLTest, LightOnTheShadedPoint) {
  for (const float height : {0.0f, 1e-3f}) {
    SCOPED_TRACE(testing::Message() << "height " << height);
    const Scene scene =
        plane(shinyMaterial(), {{"p", pointLight({0.0f, 0.0f, -kPlaneDistance + height}, 1.0f)}});
    // n·l = height / d: the fp32 position's error (1e-7 x 4) over a 1e-3 height, measured 1.9e-4.
    expectMatchesReference(scene, kSettings, 1e-3);
  }
}

// A light inside a closed, single-sided sphere lights none of its outward faces.
TEST_F(ShadingExtremesGLTest, LightInsideGeometryLightsNothingOutside) {
  Scene scene = shapeScene(makeSphere(16, 32, 0), shinyMaterial(), 4.0f);
  Scene twin = scene;
  scene.lights.push_back({"inside", pointLight({0.0f, 0.2f, 0.0f}, 50.0f, 0.9f)});
  expectSameAs(scene, twin, kSettings);
}

TEST_F(ShadingExtremesGLTest, SpotCones) {
  struct Cone {
    float inner, outer, exponent;
  };
  for (const Cone c : {Cone{0.3f, 0.3f, 0.0f}, Cone{0.0f, 1.5707963f, 0.0f},
                       Cone{0.1f, 0.5f, 1000.0f}, Cone{0.1f, 0.5f, 1.0f}}) {
    SCOPED_TRACE(testing::Message()
                 << "inner " << c.inner << " outer " << c.outer << " exponent " << c.exponent);
    // Conditioned by the cone scale (1000 at inner = outer; measured 1.5e-3) and the exponent
    // (1.6e-4 at 1000).
    expectMatchesReference(
        plane(shinyMaterial(), {{"s", spotLight(c.inner, c.outer, c.exponent, 6.0f, 8.0f)}}),
        kSettings,
        c.inner == c.outer  ? 5e-3
        : c.exponent > 1.0f ? 1e-3
                            : 5e-5);
  }
}

TEST_F(ShadingExtremesGLTest, RangesAndIntensities) {
  const glm::vec3 where(0.3f, 0.2f, -2.5f);
  // A range of 1e-6 reaches no surface; intensity 0 adds nothing: both equal the unlit plane.
  expectSameAs(plane(shinyMaterial(), {{"tiny", pointLight(where, 5.0f, 1e-6f)}}),
               plane(shinyMaterial(), {}), kSettings);
  expectSameAs(plane(shinyMaterial(), {{"off", pointLight(where, 0.0f)}}),
               plane(shinyMaterial(), {}), kSettings);
  for (const auto& [range, intensity] : {std::pair{1e9f, 3.0f}, {6.0f, 1e9f}}) {
    SCOPED_TRACE(testing::Message() << "range " << range << " intensity " << intensity);
    expectMatchesReference(plane(shinyMaterial(), {{"p", pointLight(where, intensity, range)}}),
                           kSettings);
  }
}

// A light whose reach overflows single precision (an intensity of 2e36, or a denormal cutoff,
// inside the documented ranges) rendered black with light volumes only (its sphere's vertices were
// Inf): it is drawn full screen, and every path matches the reference.
TEST_F(ShadingExtremesGLTest, AReachBeyondSinglePrecisionLightsEveryPath) {
  const glm::vec3 where(0.3f, 0.2f, -2.5f);
  expectMatchesReference(plane(shinyMaterial(), {{"p", pointLight(where, 2e36f)}}), kSettings);
  RenderSettings denormal = kSettings;
  denormal.cutoff = 1e-39f;
  expectMatchesReference(plane(shinyMaterial(), {{"p", pointLight(where, 3.0f)}}), denormal);
}

// Radiance beyond a half float's 65504: one light of intensity 1e9, and 4096 overlapping bright
// lights summed into the default RGBA16F target. The HDR target (what an EXR holds) saturates at
// 65504 instead of overflowing to +Inf, on every path; below that it still follows the reference.
// Forward, tiles and the fullscreen loop sum in fp32 and round once; light volumes blend each light
// into the half-float target, whose partial sums round to 11 bits: once a sum reaches S, a light
// adding less than S x 2^-12 adds nothing, so 4096 overlapping contributions come out low
// (measured: up to 62% low; the renderer warns, Renderer::accuracyWarning, and the default lighting
// uses tiles at that light count).
TEST_F(ShadingExtremesGLTest, HalfFloatTargetSaturatesInsteadOfOverflowing) {
  Scene many = plane(shinyMaterial(), {});
  for (int i = 0; i < 4096; ++i)
    many.lights.push_back({"p", pointLight({0.02f * static_cast<float>(i % 64) - 0.64f,
                                            0.02f * static_cast<float>(i / 64) - 0.64f, -3.0f},
                                           40.0f, 3.0f)});
  const Scene bright = plane(shinyMaterial(), {{"p", pointLight({0.3f, 0.2f, -2.5f}, 1e9f, 6.0f)}});
  for (const Scene* scene : std::array<const Scene*, 2>{&many, &bright}) {
    RenderSettings s = kSettings;
    const HdrImage ref = referenceImage(*scene, s, kPlaneDistance);
    s.hdrFormat = GL_RGBA16F;
    for (const Path& p : kPaths) {
      SCOPED_TRACE(p.name);
      const HdrImage gl = renderHdr(*scene, on(p, s));
      ASSERT_TRUE(allFinite(gl));
      int saturated = 0;
      for (std::size_t i = 0; i < ref.rgb.size(); ++i) {
        const double expected = std::min(static_cast<double>(ref.rgb[i]), 65504.0);
        // Half-float rounding of each summed term (2^-11 relative) and of the G-buffer inputs.
        if (p.lighting == Lighting::Volumes && scene == &many)
          // stalled sums only lose
          ASSERT_LE(gl.rgb[i], expected * (1.0 + 4e-3) + 1e-3) << "value " << i;
        else
          ASSERT_NEAR(gl.rgb[i], expected, 4e-3 * expected + 1e-3) << "value " << i;
        saturated += gl.rgb[i] == 65504.0f;
      }
      // The case reaches past the half-float range (volumes stall below it with the 4096 lights).
      if (!(p.lighting == Lighting::Volumes && scene == &many)) EXPECT_GT(saturated, 0);
    }
  }
}

// Zero-length, denormal and NaN normals in a file are replaced by the face normal, and zero-area
// triangles are dropped: the box's faces are flat, so each renders exactly as the intact box.
TEST_F(ShadingExtremesGLTest, BrokenNormalsAndDegenerateTrianglesRenderAsTheIntactModel) {
  Scene intact = loadScene(hostileBase());
  addTestLights(intact);
  auto normals = [](float value) {
    return [value](std::string& b) {
      for (std::size_t at = 0; at < 288; at += sizeof value)
        std::memcpy(b.data() + at, &value, sizeof value);
    };
  };
  // Six more indices after the 36: (0, 0, 0) and (1, 1, 2), both zero-area.
  auto degenerate = [](nlohmann::json& j) {
    j["accessors"][0]["count"] = 42;
    j["bufferViews"][0]["byteLength"] = 84;
    j["buffers"][0]["byteLength"] = 852;
  };
  auto appendIndices = [](std::string& b) {
    const std::uint16_t extra[6] = {0, 0, 0, 1, 1, 2};
    b.append(reinterpret_cast<const char*>(extra), sizeof extra);
  };
  const std::pair<const char*, std::filesystem::path> broken[] = {
      {"zero", mutatedBox("zero-normals", {}, normals(0.0f))},
      {"denormal", mutatedBox("denormal-normals", {}, normals(1e-40f))},
      {"nan", mutatedBox("nan-normals", {}, normals(std::numeric_limits<float>::quiet_NaN()))},
      {"degenerate", mutatedBox("degenerate-triangles", degenerate, appendIndices)}};
  for (const auto& [name, file] : broken) {
    SCOPED_TRACE(name);
    Scene scene = loadScene(file);
    scene.lights = intact.lights;
    expectSameAs(scene, intact, kSettings);
  }
}

}  // namespace
}  // namespace illum::test
