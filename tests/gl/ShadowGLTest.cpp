// Shadows against exact visibility (docs/lighting.md, "Shadows"): a box on a plane under a sun, a
// spot and a point light, each casting, rendered by every technique and compared with the double
// reference, whose V is a ray against the scene's triangles. Away from the shadow's edges each
// image matches the reference as closely as unshadowed ones do; along them, the share of pixels
// whose visibility is wrong is bounded.
#include "passes/ShadowPass.hpp"
#include "scene/Shapes.hpp"
#include "shading/Visibility.hpp"
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace illum::test {
namespace {

class ShadowGLTest : public GLTest {};

constexpr int kWidth = 160, kHeight = 120;

Material matte(glm::vec3 kd) {
  Material m;
  m.kd = kd;
  m.ks = glm::vec3(0.0f);
  return m;
}

// A floor (y = -2, 16 wide) and a box on it, seen from the origin looking down 35 degrees; a
// blended one has alpha 0.5.
Scene boxOnPlane(Light light, AlphaMode box = AlphaMode::Opaque,
                 AlphaMode floor = AlphaMode::Opaque) {
  Scene scene;
  scene.source = "(box on a plane)";
  scene.materials = {matte({0.7f, 0.7f, 0.7f}), matte({0.6f, 0.5f, 0.4f})};
  const AlphaMode modes[] = {floor, box};
  for (int m = 0; m < 2; ++m) {
    scene.materials[static_cast<std::size_t>(m)].alphaMode = modes[m];
    scene.materials[static_cast<std::size_t>(m)].baseColor.a =
        modes[m] == AlphaMode::Blend ? 0.5f : 1.0f;
  }
  scene.meshes.push_back({"floor", {makePlane(48, 0)}});
  scene.meshes.push_back({"box", {makeBox(1)}});
  scene.instances.push_back(
      {0, glm::scale(glm::translate(glm::mat4(1.0f), {0, -2, -8}), glm::vec3(8, 1, 8))});
  scene.instances.push_back(
      {1, glm::scale(glm::translate(glm::mat4(1.0f), {0, -1.3f, -7.5f}), glm::vec3(0.7f))});
  Camera camera;
  camera.world = glm::rotate(glm::mat4(1.0f), -0.6f, glm::vec3(1, 0, 0));
  camera.yfov = 0.9f;
  camera.znear = 0.1f;
  camera.zfar = 60.0f;
  scene.camera = camera;
  light.castShadows = true;
  scene.lights = {light};
  scene.defaultLight = false;
  return scene;
}

Light sun() {
  DirectionalLight d;
  d.direction = glm::normalize(glm::vec3(0.8f, -0.6f, 0.5f));
  d.intensity = 2.0f;
  return {"sun", d};
}
Light spot() {
  SpotLight s;
  s.position = {2.5f, 1.0f, -5.0f};
  s.direction = glm::normalize(glm::vec3(-0.5f, -2.0f, -8.0f) - s.position);
  s.innerCone = 0.7f;
  s.outerCone = 1.0f;
  s.intensity = 40.0f;
  return {"spot", s};
}
Light point() {
  PointLight p;
  p.position = {1.3f, 0.2f, -6.5f};
  p.intensity = 12.0f;
  return {"point", p};
}

// The reference at every pixel centre: radiance with exact visibility, the same without
// shadows, and V. `geometryEdge` marks pixels whose neighbours see another face (a silhouette,
// where rasterisation and a ray may disagree by a pixel).
struct Reference {
  HdrImage shadowed, unshadowed;
  std::vector<double> visibility;
  std::vector<bool> geometryEdge;
  std::vector<int> material;      // what the pixel sees, -1: nothing
  std::vector<glm::dvec3> point;  // where, in the world
};

Reference reference(const Scene& scene, const RenderSettings& settings) {
  const reference::SceneRays rays(scene);
  Reference r{{kWidth, kHeight, std::vector<float>(kWidth * kHeight * 3)},
              {kWidth, kHeight, std::vector<float>(kWidth * kHeight * 3)},
              std::vector<double>(kWidth * kHeight, 1.0),
              std::vector<bool>(kWidth * kHeight, false),
              std::vector<int>(kWidth * kHeight, -1),
              std::vector<glm::dvec3>(kWidth * kHeight)};
  std::vector<int> face(kWidth * kHeight, -1);
  const glm::dmat3 toWorld(scene.camera->world);
  const double t = std::tan(static_cast<double>(scene.camera->yfov) / 2.0);
  const double aspect = static_cast<double>(kWidth) / kHeight;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const glm::dvec3 ray =
          glm::normalize(toWorld * glm::dvec3(((x + 0.5) / kWidth * 2.0 - 1.0) * t * aspect,
                                              (1.0 - (y + 0.5) / kHeight * 2.0) * t, -1.0));
      const auto hit = rays.nearest(glm::dvec3(0.0), ray);
      if (!hit) continue;
      const glm::dvec3 n = glm::dot(hit->n, ray) < 0.0 ? hit->n : -hit->n;
      face[static_cast<std::size_t>(y * kWidth + x)] =
          hit->material * 8 + static_cast<int>(glm::dot(n, glm::dvec3(1, 2, 4)) + 4.5);
      const reference::Surface s =
          referenceSurface(scene.material(hit->material), settings, hit->p, n);
      const auto& light = scene.lights[0];
      reference::Incident in = referenceIncident(light, hit->p, settings.cutoff);
      const reference::Terms open = reference::lightTerms(s, in);
      in.visibility = rays.visibility(light, hit->p);
      const reference::Terms lit = reference::lightTerms(s, in);
      r.visibility[static_cast<std::size_t>(y * kWidth + x)] = in.visibility;
      r.material[static_cast<std::size_t>(y * kWidth + x)] = hit->material;
      r.point[static_cast<std::size_t>(y * kWidth + x)] = hit->p;
      const double alpha = scene.material(hit->material).alphaMode == AlphaMode::Blend
                               ? scene.material(hit->material).baseColor.a
                               : 1.0;
      for (int c = 0; c < 3; ++c) {
        r.shadowed.at(x, y)[c] = static_cast<float>(alpha * (lit.diffuse + lit.specular)[c]);
        r.unshadowed.at(x, y)[c] = static_cast<float>(alpha * (open.diffuse + open.specular)[c]);
      }
    }
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int u = std::clamp(x + dx, 0, kWidth - 1), v = std::clamp(y + dy, 0, kHeight - 1);
          if (face[static_cast<std::size_t>(v * kWidth + u)] !=
              face[static_cast<std::size_t>(y * kWidth + x)])
            r.geometryEdge[static_cast<std::size_t>(y * kWidth + x)] = true;
        }
  return r;
}

// Whether V changes within `radius` pixels of (x, y): a shadow edge, where a map's texels and its
// filter blur it.
bool nearShadowEdge(const Reference& r, int x, int y, int radius) {
  const double v = r.visibility[static_cast<std::size_t>(y * kWidth + x)];
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const int u = std::clamp(x + dx, 0, kWidth - 1), w = std::clamp(y + dy, 0, kHeight - 1);
      if (r.visibility[static_cast<std::size_t>(w * kWidth + u)] != v) return true;
    }
  return false;
}

struct Comparison {
  double worstAway = 0.0;  // relative error away from edges
  int awayPixels = 0, shadowedAway = 0;
  int edgePixels = 0, wrongAtEdges = 0;  // |V_gl - V_exact| > 0.5
};

// The GL image against the reference: relative error (floor 1e-3 of the brightest unshadowed
// pixel) away from edges; at edges, V_gl = L_gl / L_unshadowed where the light reaches.
Comparison compare(const HdrImage& gl, const Reference& r, int edgeRadius, int onlyMaterial = -1) {
  double brightest = 0.0;
  for (float v : r.unshadowed.rgb) brightest = std::max(brightest, static_cast<double>(v));
  const double floor = 1e-3 * brightest;
  Comparison c;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const auto i = static_cast<std::size_t>(y * kWidth + x);
      if (r.geometryEdge[i] || (onlyMaterial >= 0 && r.material[i] != onlyMaterial)) continue;
      double open = 0.0, lit = 0.0;
      for (int k = 0; k < 3; ++k) open += r.unshadowed.at(x, y)[k], lit += gl.at(x, y)[k];
      if (nearShadowEdge(r, x, y, edgeRadius)) {
        if (open < 0.02 * brightest) continue;  // the light barely reaches: V is not seen
        ++c.edgePixels;
        c.wrongAtEdges += std::abs(lit / open - r.visibility[i]) > 0.5;
        continue;
      }
      ++c.awayPixels;
      c.shadowedAway += r.visibility[i] == 0.0 && open > 0.02 * brightest;
      for (int k = 0; k < 3; ++k) {
        const double g = gl.at(x, y)[k], ref = r.shadowed.at(x, y)[k];
        c.worstAway = std::max(c.worstAway, std::abs(g - ref) / (std::abs(ref) + floor));
      }
    }
  return c;
}

struct Technique {
  const char* name;
  RenderPath path;
  Lighting lighting;
};
const Technique kTechniques[] = {{"volumes", RenderPath::Deferred, Lighting::Volumes},
                                 {"fullscreen", RenderPath::Deferred, Lighting::Fullscreen},
                                 {"tiled", RenderPath::Deferred, Lighting::Tiled},
                                 {"clustered", RenderPath::Deferred, Lighting::Clustered},
                                 {"forward", RenderPath::Forward, Lighting::Auto}};

RenderSettings settingsFor(const Technique& t) {
  RenderSettings s = exactSettings(kWidth, kHeight);
  s.path = t.path;
  s.lighting = t.lighting;
  s.ambient = glm::vec3(0.0f);
  return s;
}

void expectShadowsMatch(const Scene& scene) {
  const Reference r = reference(scene, settingsFor(kTechniques[0]));
  for (const Technique& t : kTechniques) {
    const RenderSettings s = settingsFor(t);
    const Comparison c = compare(renderHdr(scene, s), r, 4);
    SCOPED_TRACE(std::string(t.name) + ", " + scene.lights[0].name);
    // The scene has a shadow to get right, away from its edges and along them.
    ASSERT_GT(c.shadowedAway, 40);
    ASSERT_GT(c.edgePixels, 50);
    EXPECT_LT(c.worstAway, referenceTolerance(t.path));
    EXPECT_LT(c.wrongAtEdges, c.edgePixels / 20) << c.wrongAtEdges << " of " << c.edgePixels;
  }
}

TEST_F(ShadowGLTest, EveryTechniqueMatchesExactVisibilityUnderASun) {
  expectShadowsMatch(boxOnPlane(sun()));
}
TEST_F(ShadowGLTest, EveryTechniqueMatchesExactVisibilityUnderASpot) {
  expectShadowsMatch(boxOnPlane(spot()));
}
TEST_F(ShadowGLTest, EveryTechniqueMatchesExactVisibilityUnderAPointLight) {
  expectShadowsMatch(boxOnPlane(point()));
}

// Blended surfaces receive shadows (TransparentPass): a blended floor under the opaque box.
TEST_F(ShadowGLTest, ABlendedSurfaceReceivesShadows) {
  expectShadowsMatch(boxOnPlane(sun(), AlphaMode::Opaque, AlphaMode::Blend));
}

// ... and cast none: the floor under a blended box is lit everywhere, as exact visibility says.
TEST_F(ShadowGLTest, ABlendedSurfaceCastsNoShadow) {
  const Scene scene = boxOnPlane(sun(), AlphaMode::Blend);
  const Reference r = reference(scene, settingsFor(kTechniques[0]));
  const Comparison c = compare(renderHdr(scene, settingsFor(kTechniques[0])), r, 4, 0);
  EXPECT_EQ(c.edgePixels, 0);
  EXPECT_GT(c.awayPixels, 10000);
  EXPECT_LT(c.worstAway, referenceTolerance(RenderPath::Deferred));
}

// Gouraud evaluates V per vertex, like the rest of its model: a floor pixel whose surrounding
// vertices (the 4 x 4 around its cell of the 48 x 48 grid) all have V = 0 is dark, one whose
// vertices all have V = 1 is as without shadows.
TEST_F(ShadowGLTest, GouraudShadowsPerVertex) {
  for (const Light& light : {sun(), spot(), point()}) {
    SCOPED_TRACE(light.name);
    const Scene scene = boxOnPlane(light);
    const reference::SceneRays rays(scene);
    RenderSettings s = settingsFor(kTechniques[0]);
    s.path = RenderPath::Gouraud;
    const HdrImage shadowed = renderHdr(scene, s);
    s.shadows.enabled = false;
    const HdrImage open = renderHdr(scene, s);
    const Reference r = reference(scene, s);
    constexpr double kCell = 16.0 / 48.0;  // the floor: [-8, 8] x [-16, 0] at y = -2
    const auto vertexV = [&](int i, int j) {
      return rays.visibility(scene.lights[0], {-8.0 + i * kCell, -2.0, -16.0 + j * kCell});
    };
    int dark = 0, lit = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const auto i = static_cast<std::size_t>(y * kWidth + x);
        if (r.geometryEdge[i] || r.material[i] != 0) continue;
        const int ci = static_cast<int>(std::floor((r.point[i].x + 8.0) / kCell));
        const int cj = static_cast<int>(std::floor((r.point[i].z + 16.0) / kCell));
        double lo = 1.0, hi = 0.0;
        for (int dj = -1; dj <= 2; ++dj)
          for (int di = -1; di <= 2; ++di) {
            const double v = vertexV(ci + di, cj + dj);
            lo = std::min(lo, v), hi = std::max(hi, v);
          }
        if (lo != hi || open.at(x, y)[0] < 0.05f) continue;
        (hi == 0.0 ? dark : lit) += 1;
        for (int k = 0; k < 3; ++k) {
          const float expected = hi == 0.0 ? 0.0f : open.at(x, y)[k];
          EXPECT_NEAR(shadowed.at(x, y)[k], expected, 1e-4f * open.at(x, y)[k] + 1e-7f)
              << x << "," << y;
        }
      }
    EXPECT_GT(dark, 30);
    EXPECT_GT(lit, 1000);
  }
}

// The shadows view shows the first casting light's V, tinted by the map each pixel uses: dark in
// the exact shadow, bright where lit, and the sun's floor in more than one cascade.
TEST_F(ShadowGLTest, TheShadowsViewShowsVisibilityByCascade) {
  const Scene scene = boxOnPlane(sun());
  RenderSettings s = settingsFor(kTechniques[0]);
  s.view = View::Shadows;
  const LdrImage view = renderLdr(scene, s);
  const Reference r = reference(scene, s);
  std::vector<std::array<int, 3>> tints;
  int dark = 0, lit = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const auto i = static_cast<std::size_t>(y * kWidth + x);
      if (r.geometryEdge[i] || r.material[i] != 0 || nearShadowEdge(r, x, y, 4)) continue;
      const std::uint8_t* c = view.at(x, y);
      const int brightest = std::max({c[0], c[1], c[2]});
      if (r.visibility[i] == 0.0) {
        ++dark;
        EXPECT_LT(brightest, 80) << x << "," << y;
      } else {
        ++lit;
        EXPECT_GT(brightest, 200) << x << "," << y;
        const std::array<int, 3> tint{c[0] > 128, c[1] > 128, c[2] > 128};
        if (std::find(tints.begin(), tints.end(), tint) == tints.end()) tints.push_back(tint);
      }
    }
  EXPECT_GT(dark, 40);
  EXPECT_GT(lit, 1000);
  EXPECT_GE(tints.size(), 2u) << "one cascade over the whole floor";
}

// The shadow-maps view shows every layer's depths: the sun's four cascades in a 2x2 grid of squares
// from the top left, the spot's one map, the point light's six cube faces in a 3x2 grid; each
// texel's grey is 1 - its depth, linear from the map's near plane to its far plane, where depth is
// what a ray through the texel from the near plane meets (exact, against the scene's triangles);
// black beside the grid.
TEST_F(ShadowGLTest, TheShadowMapsViewShowsEachLayersDepths) {
  for (const Light& light : {sun(), spot(), point()}) {
    SCOPED_TRACE(light.name);
    const Scene scene = boxOnPlane(light);
    RenderSettings s = settingsFor(kTechniques[0]);
    s.view = View::ShadowMaps;
    const LdrImage view = renderLdr(scene, s);
    const ShadowLayout layout = ShadowLayout::of(scene.lights, s.shadows);
    LightList lights;
    lights.update(scene.lights, glm::inverse(glm::dmat4(scene.camera->world)), s.cutoff, layout);
    const auto views =
        shadowViews(layout, s.shadows, lights, scene.camera->projection(float(kWidth) / kHeight),
                    scene.bounds());
    const int layers = static_cast<int>(views.size());
    ASSERT_EQ(layers, layout.layers);
    const int columns = static_cast<int>(std::ceil(std::sqrt(layers)));
    const int rows = (layers + columns - 1) / columns;
    const int side = std::min(kWidth / columns, kHeight / rows);
    const reference::SceneRays rays(scene);
    int compared = 0, wrong = 0, box = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const std::uint8_t* c = view.at(x, y);
        const int layer = (y / side) * columns + x / side;
        if (x >= columns * side || layer >= layers) {
          EXPECT_EQ(c[0] + c[1] + c[2], 0) << x << "," << y;
          continue;
        }
        const ShadowView& v = views[static_cast<std::size_t>(layer)];
        const glm::dvec2 ndc((x % side + 0.5) / side * 2.0 - 1.0,
                             1.0 - (y % side + 0.5) / side * 2.0);
        const glm::dmat4 toWorld =
            glm::inverse(glm::dmat4(v.draw.projection) * glm::dmat4(v.draw.view));
        const auto world = [&](double z) {
          const glm::dvec4 w = toWorld * glm::dvec4(ndc, z, 1.0);
          return glm::dvec3(w) / w.w;
        };
        // Along the ray from the near to the far plane, depth along the map's axis is linear.
        const glm::dvec3 from = world(-1.0), to = world(1.0);
        const double length = glm::length(to - from);
        const auto hit = rays.nearest(from, (to - from) / length);
        const double depth = hit ? std::clamp(hit->t / length, 0.0, 1.0) : 1.0;
        if (hit && hit->material == 1) ++box;
        ++compared;
        if (std::abs(c[0] - 255.0 * (1.0 - depth)) > 3.0) ++wrong;
        EXPECT_EQ(c[0], c[1]);
        EXPECT_EQ(c[0], c[2]);
      }
    EXPECT_LT(wrong, compared / 50) << "of " << compared;  // a texel's step at the box's edges
    EXPECT_GT(box, 40);
  }
}

// Stable cascades: as the camera moves, each cascade keeps its size (its span changes only in steps
// of 2^(1/8)) and its texel grid stays where it was in the world (a world point's texel coordinates
// change by whole texels only), so shadow edges do not crawl.
TEST_F(ShadowGLTest, CascadesKeepTheirTexelGridAsTheCameraMoves) {
  const Scene scene = boxOnPlane(sun());
  ShadowSettings settings;
  ShadowLayout layout = ShadowLayout::of(scene.lights, settings);
  ASSERT_EQ(layout.layers, settings.cascades);
  const glm::mat4 projection = scene.camera->projection(4.0f / 3.0f);
  const glm::dvec4 probe(0.3, -2.0, -7.0, 1.0);  // on the floor
  const auto texel = [&](const ShadowView& v) {
    const glm::dvec4 q = glm::dmat4(v.draw.projection) * glm::dmat4(v.draw.view) * probe;
    return glm::dvec2(q) * (settings.resolution / 2.0);
  };
  LightList lights;
  std::vector<ShadowView> before;
  std::vector<int> resized(static_cast<std::size_t>(settings.cascades), 0);
  int kept = 0;
  for (int step = 0; step <= 40; ++step) {  // 40 steps of 1 mm to the right and 0.5 mm back
    const double dx = 0.001 * step;
    const glm::dmat4 view = glm::translate(glm::dmat4(1.0), glm::dvec3(-dx, 0.0, -0.5 * dx)) *
                            glm::inverse(glm::dmat4(scene.camera->world));
    lights.update(scene.lights, view, 1.0f / 256.0f, layout);
    const auto views = shadowViews(layout, settings, lights, projection, scene.bounds());
    ASSERT_EQ(views.size(), static_cast<std::size_t>(settings.cascades));
    for (std::size_t c = 0; step > 0 && c < views.size(); ++c) {
      if (views[c].draw.projection[0][0] != before[c].draw.projection[0][0]) {
        ++resized[c];
        continue;
      }
      ++kept;
      const glm::dvec2 moved = texel(views[c]) - texel(before[c]);
      EXPECT_NEAR(moved.x, std::round(moved.x), 1e-3) << "cascade " << c << " at " << dx;
      EXPECT_NEAR(moved.y, std::round(moved.y), 1e-3) << "cascade " << c << " at " << dx;
    }
    before = views;
  }
  for (const int r : resized) EXPECT_LE(r, 1);
  EXPECT_GT(kept, 150);
}

}  // namespace
}  // namespace illum::test
