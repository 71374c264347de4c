// Gouraud shading: exact interpolation of the reference at the vertices, flat = the provoking
// vertex, convergence to per-pixel shading as the tessellation rises, and the course's Blinn-Phong
// question.
#include "image/ImageMetrics.hpp"
#include "scene/Shapes.hpp"
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/Scenes.hpp"

#include <glm/geometric.hpp>

namespace illum::test {
namespace {

constexpr float kHalf = 3.5f;  // the quad at kPlaneDistance just covers the view

// shinyMaterial(), a little shinier for the highlights these tests measure.
Material shiny(float shininess = 32.0f) {
  Material m = shinyMaterial();
  m.ks = glm::vec3(0.6f);
  m.shininess = shininess;
  return m;
}

// Barycentric coordinates of q in triangle (a, b, c), in the plane's 2D coordinates.
glm::dvec3 barycentric(glm::dvec2 q, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  const double d = (b.y - c.y) * (a.x - c.x) + (c.x - b.x) * (a.y - c.y);
  const double u = ((b.y - c.y) * (q.x - c.x) + (c.x - b.x) * (q.y - c.y)) / d;
  const double v = ((c.y - a.y) * (q.x - c.x) + (a.x - c.x) * (q.y - c.y)) / d;
  return {u, v, 1.0 - u - v};
}

class GouraudGLTest : public GLTest,
                      public ::testing::WithParamInterface<std::tuple<RenderPath, ShadingModel>> {};

// facingPlane's quad is v0 (-h,-h), v1 (h,-h), v2 (h,h), v3 (-h,h) drawn as (0,1,2) and (0,2,3). On
// a plane of constant depth perspective-correct interpolation is affine, so each pixel must hold
// the barycentric mix of the reference radiance at the three corners (smooth), or the last corner's
// (flat: GL's provoking vertex). Pixels within a pixel of the shared diagonal are skipped.
TEST_P(GouraudGLTest, InterpolatesTheReferenceAtTheVertices) {
  const auto [path, model] = GetParam();
  const bool flat = path == RenderPath::GouraudFlat;
  Scene scene = facingPlane(shiny(), kPlaneDistance, kHalf);
  scene.lights.push_back(standardLight(LIGHT_POINT));
  RenderSettings settings = exactSettings(96, 64);
  settings.path = path;
  settings.model = model;
  const HdrImage gl = renderHdr(scene, settings);
  const glm::dvec2 corner[4] = {{-kHalf, -kHalf}, {kHalf, -kHalf}, {kHalf, kHalf}, {-kHalf, kHalf}};
  glm::dvec3 atCorner[4];
  for (int i = 0; i < 4; ++i)
    atCorner[i] = referenceRadiance(scene, settings, glm::dvec3(corner[i], -kPlaneDistance),
                                    glm::dvec3(0, 0, 1));
  const double t = std::tan(0.45), aspect = 96.0 / 64.0;
  double worst = 0.0;
  int checked = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 96; ++x) {
      const glm::dvec2 q =
          glm::dvec2(((x + 0.5) / 96 * 2 - 1) * t * aspect, (1 - (y + 0.5) / 64 * 2) * t) *
          double(kPlaneDistance);
      if (std::abs(q.x - q.y) < 2.0 * kPlaneDistance * t / 64) continue;
      const bool first = q.y < q.x;  // below the diagonal v0 -> v2: triangle (0, 1, 2)
      const int a = 0, b = first ? 1 : 2, c = first ? 2 : 3;
      const glm::dvec3 w = barycentric(q, corner[a], corner[b], corner[c]);
      const glm::dvec3 expected =
          flat ? atCorner[c] : w.x * atCorner[a] + w.y * atCorner[b] + w.z * atCorner[c];
      for (int k = 0; k < 3; ++k)
        worst = std::max(worst,
                         std::abs(gl.at(x, y)[k] - expected[k]) / (std::abs(expected[k]) + 1e-3));
      ++checked;
    }
  EXPECT_GT(checked, 5000);
  // fp32 per-vertex shading and interpolation: a few ulps (forward per-pixel measures 1.4e-5).
  EXPECT_LE(worst, 1e-4);
}

// pbr's per-vertex sums are three factors of the fragment's colours (gouraud.vert)
INSTANTIATE_TEST_SUITE_P(
    SmoothAndFlat, GouraudGLTest,
    ::testing::Combine(::testing::Values(RenderPath::Gouraud, RenderPath::GouraudFlat),
                       ::testing::Values(ShadingModel::Phong, ShadingModel::Pbr)),
    [](const auto& info) {
      return std::string(std::get<0>(info.param) == RenderPath::Gouraud ? "Smooth" : "Flat") +
             (std::get<1>(info.param) == ShadingModel::Pbr ? "Pbr" : "Phong");
    });

Scene sphere(int rings, const Material& m) {
  Scene scene = shapeScene(makeSphere(rings, 2 * rings, 0), m, 3.0f);
  scene.lights.push_back({"point", pointLight({1.5f, 1.5f, 2.5f}, 6.0f)});
  return scene;
}

HdrImage renderPath(const Scene& scene, RenderPath path, View view = View::Final) {
  RenderSettings s = exactSettings(128, 128, view);
  s.path = path;
  return renderHdr(scene, s);
}

class GouraudConvergenceGLTest : public GLTest {};

TEST_F(GouraudConvergenceGLTest, ErrorFallsAsTessellationRises) {
  double previous = 1e30, first = 0.0, last = 0.0;
  for (const int rings : {6, 12, 24, 48, 96}) {
    const Scene s = sphere(rings, shiny());
    const double error =
        compareImages(renderPath(s, RenderPath::Gouraud), renderPath(s, RenderPath::Forward), 1.0)
            .meanAbs;
    EXPECT_LT(error, previous) << rings << " rings";
    previous = error;
    if (rings == 6) first = error;
    last = error;
  }
  EXPECT_LT(last, first / 8.0);
}

TEST_F(GouraudConvergenceGLTest, CoarseSphereMissesTheHighlightBetweenVertices) {
  const Scene coarse = sphere(6, shiny(64.0f));
  const HdrImage gouraud = renderPath(coarse, RenderPath::Gouraud, View::Specular);
  const HdrImage pixel = renderPath(coarse, RenderPath::Forward, View::Specular);
  const float peak = *std::max_element(pixel.rgb.begin(), pixel.rgb.end());
  float worst = 0.0f;
  std::size_t at = 0;
  for (std::size_t i = 0; i < pixel.rgb.size(); ++i)
    if (std::abs(gouraud.rgb[i] - pixel.rgb[i]) > worst)
      worst = std::abs(gouraud.rgb[i] - pixel.rgb[i]), at = i;
  EXPECT_GT(worst, 0.2f * peak);          // a large error...
  EXPECT_GT(pixel.rgb[at], 0.3f * peak);  // ...inside the per-pixel highlight
}

// Exercise 3: at the same exponent Blinn-Phong's highlight is broader than Phong's; n·h's angle is
// about half r·e's, so the exponent must grow about 4x to match. Measured as the area above half
// the peak.
class GouraudBlinnPhongGLTest : public GLTest {};

TEST_F(GouraudBlinnPhongGLTest, FourTimesTheShininessMatchesPhongsHighlightBetter) {
  auto area = [](ShadingModel model, float s) {
    Scene scene = sphere(96, shiny(s));
    RenderSettings settings = exactSettings(160, 160, View::Specular);
    settings.path = RenderPath::Forward;
    settings.model = model;
    return static_cast<double>(areaAbove(renderHdr(scene, settings), 0.5));
  };
  const double phong = area(ShadingModel::Phong, 32.0f);
  const double blinn = area(ShadingModel::BlinnPhong, 32.0f),
               blinn4 = area(ShadingModel::BlinnPhong, 128.0f);
  EXPECT_GT(phong, 20.0);
  EXPECT_GT(blinn, 1.5 * phong);
  EXPECT_LT(std::abs(blinn4 - phong), std::abs(blinn - phong));
}

}  // namespace
}  // namespace illum::test
