// Blended surfaces against the reference of docs/lighting.md, "Transparency": each blended
// fragment's full local model composited over what is behind it, L = a Ls + (1 - a) L_behind, back
// to front, on every path that lights the opaque image.
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/ImageCompare.hpp"
#include "support/Scenes.hpp"

#include <glm/geometric.hpp>

namespace illum::test {
namespace {

constexpr float kBack = kPlaneDistance;

Material blended(glm::vec3 color, float alpha) {
  Material m = shinyMaterial();
  m.kd = color;
  m.baseColor.a = alpha;
  m.alphaMode = AlphaMode::Blend;
  return m;
}

std::vector<Light> lights() {
  return {standardLight(LIGHT_POINT),
          {"key", directionalLight(glm::normalize(glm::vec3(0.2f, -0.3f, -1.0f)), 0.9f)}};
}

// One scene of the opaque plane and blended planes at `fronts` (distance, material), in that order.
Scene layered(const std::vector<std::pair<float, Material>>& fronts) {
  Scene scene = facingPlane(shinyMaterial(), kBack);
  for (const auto& [distance, material] : fronts) {
    Scene front = facingPlane(material, distance);
    front.meshes[0].primitives[0].material = static_cast<int>(scene.materials.size());
    scene.materials.push_back(material);
    scene.instances.push_back({static_cast<int>(scene.meshes.size()), glm::mat4(1.0f)});
    scene.meshes.push_back(front.meshes[0]);
  }
  scene.lights = lights();
  return scene;
}

// The reference: each plane alone, composited back to front.
HdrImage referenceComposite(std::vector<std::pair<float, Material>> fronts,
                            const RenderSettings& settings) {
  Scene back = facingPlane(shinyMaterial(), kBack);
  back.lights = lights();
  HdrImage image = referenceImage(back, settings, kBack);
  std::sort(fronts.begin(), fronts.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [distance, material] : fronts) {
    Scene front = facingPlane(material, distance);
    front.lights = lights();
    const HdrImage layer = referenceImage(front, settings, distance);
    const float a = material.baseColor.a;
    for (std::size_t i = 0; i < image.rgb.size(); ++i)
      image.rgb[i] = a * layer.rgb[i] + (1.0f - a) * image.rgb[i];
  }
  return image;
}

struct Way {
  RenderPath path;
  Lighting lighting;
};
const Way kWays[] = {{RenderPath::Deferred, Lighting::Volumes},
                     {RenderPath::Deferred, Lighting::Fullscreen},
                     {RenderPath::Deferred, Lighting::Tiled},
                     {RenderPath::Deferred, Lighting::Clustered},
                     {RenderPath::Forward, Lighting::Auto}};

class TransparencyGLTest : public GLTest {};

TEST_F(TransparencyGLTest, AHalfTransparentQuadMixesWithTheLitQuadBehind) {
  const std::vector<std::pair<float, Material>> fronts{{2.0f, blended({0.2f, 0.6f, 0.9f}, 0.5f)}};
  RenderSettings settings = exactSettings(64, 48);
  const HdrImage ref = referenceComposite(fronts, settings);
  for (const Way& way : kWays) {
    settings.path = way.path;
    settings.lighting = way.lighting;
    const RelativeError e = relativeError(renderHdr(layered(fronts), settings), ref, 1e-3);
    EXPECT_LE(e.worst, referenceTolerance(way.path))
        << toString(way.path) << " " << toString(way.lighting) << " at " << e.x << "," << e.y
        << ": gl " << e.gl << " ref " << e.ref;
  }
  // Not vacuous: the blend is far from either plane alone.
  Scene opaqueFront = layered(fronts);
  opaqueFront.materials[1].alphaMode = AlphaMode::Opaque;
  EXPECT_GT(relativeError(renderHdr(opaqueFront, settings), ref, 1e-3).worst, 0.05);
}

TEST_F(TransparencyGLTest, BlendedQuadsAreSortedBackToFrontWhateverTheirOrder) {
  const Material near = blended({0.9f, 0.3f, 0.2f}, 0.4f), far = blended({0.2f, 0.8f, 0.3f}, 0.7f);
  const std::vector<std::pair<float, Material>> nearFirst{{2.0f, near}, {2.6f, far}},
      farFirst{{2.6f, far}, {2.0f, near}};
  RenderSettings settings = exactSettings(64, 48);
  const HdrImage ref = referenceComposite(nearFirst, settings);
  for (const Way& way : kWays) {
    settings.path = way.path;
    settings.lighting = way.lighting;
    for (const bool nearIsFirst : {true, false}) {
      const Scene scene = layered(nearIsFirst ? nearFirst : farFirst);
      const RelativeError e = relativeError(renderHdr(scene, settings), ref, 1e-3);
      // Forward: two fp32 blends over each other, measured 1.8e-4 worst (one blend: under 5e-5).
      const double tolerance =
          way.path == RenderPath::Forward ? 2.5e-4 : referenceTolerance(way.path);
      EXPECT_LE(e.worst, tolerance) << toString(way.path) << " " << toString(way.lighting)
                                    << (nearIsFirst ? " near first" : " far first");
    }
  }
}

}  // namespace
}  // namespace illum::test
