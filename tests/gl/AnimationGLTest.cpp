// Skins and morph targets posed on the GPU (shaders/pose.comp) against the double-precision
// reference of docs/lighting.md's "Animation" (support/Skinning.cpp), drawn as static meshes, on
// every path and lighting technique; a node animation's frames differ where it moves and nowhere
// else.
#include "render/Renderer.hpp"
#include "scene/GltfLoader.hpp"
#include "support/Analytic.hpp"
#include "support/Files.hpp"
#include "support/GlEnvironment.hpp"
#include "support/ImageCompare.hpp"
#include "support/Models.hpp"
#include "support/Skinning.hpp"

#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

namespace illum::test {
namespace {

class AnimationGLTest : public GLTest {};

struct Technique {
  RenderPath path;
  Lighting lighting;
};
constexpr Technique kTechniques[] = {
    {RenderPath::Forward, Lighting::Auto},        {RenderPath::Gouraud, Lighting::Auto},
    {RenderPath::GouraudFlat, Lighting::Auto},    {RenderPath::Deferred, Lighting::Volumes},
    {RenderPath::Deferred, Lighting::Fullscreen}, {RenderPath::Deferred, Lighting::Tiled},
    {RenderPath::Deferred, Lighting::Clustered}};

std::string name(const Technique& t) {
  return std::string(toString(t.path)) + " " + toString(t.lighting);
}

RenderSettings settingsFor(const Technique& t) {
  RenderSettings s = exactSettings(160, 120);
  s.path = t.path;
  s.lighting = t.lighting;
  return s;
}

// Both drawn from the posed scene's framing, so that only the vertices differ.
Scene framed(Scene scene, const Camera& camera) {
  scene.camera = camera;
  return scene;
}

Camera framing(const Scene& scene) { return Camera::framing(scene.bounds(), 160.0f / 120.0f); }

// Where the float skinning differs from the double one a pixel centre can fall on the other side of
// an edge; elsewhere the shading is the same to fp32 rounding.
void expectSameImage(const Scene& gpu, const Scene& reference, const Technique& t,
                     const std::string& what) {
  const LdrImage a = renderLdr(gpu, settingsFor(t)), b = renderLdr(reference, settingsFor(t));
  const Difference d = compare(a, b, 2);
  EXPECT_LE(d.fractionOver, 0.002)
      << what << ", " << name(t) << ": " << writeDiff(a, b, "animation_" + what);
  EXPECT_GT(*std::max_element(a.rgb.begin(), a.rgb.end()), 40) << what << ": drawn";
}

// With every joint matrix the identity, the skinned mesh is the mesh as stored.
TEST_F(AnimationGLTest, IdentityJointMatricesGiveTheUnskinnedMesh) {
  Scene skinned = loadGltf(testData("gltf/RiggedSimple/glTF-Embedded/RiggedSimple.gltf"));
  addTestLights(skinned);
  for (glm::mat4& j : skinned.instances[0].pose->joints) j = glm::mat4(1.0f);
  skinned.instances[0].pose->bounds = skinned.meshes[0].primitives[0].bounds;
  Scene plain = skinned;
  plain.instances[0].pose.reset();
  skinned = framed(skinned, framing(plain));
  plain = framed(plain, *skinned.camera);
  for (const Technique& t : kTechniques) expectSameImage(skinned, plain, t, "identity");
}

// RiggedSimple bent at t = 1 s: its bone turned and scaled, posed on the GPU, against the double
// reference's skinning of the same vertices.
TEST_F(AnimationGLTest, ABentSkinMatchesTheDoubleReference) {
  Scene scene = loadGltf(testData("gltf/RiggedSimple/glTF-Embedded/RiggedSimple.gltf"));
  addTestLights(scene);
  animate(scene, 1.0f);
  Scene reference = referencePosed(scene, 1.0);
  scene = framed(scene, framing(reference));
  reference = framed(reference, *scene.camera);
  for (const Technique& t : kTechniques) expectSameImage(scene, reference, t, "bent");
  // and it is bent: the rest pose is another image
  Scene rest = referencePosed(scene, 0.0);
  rest.camera = scene.camera;
  const Difference d = compare(renderLdr(rest, settingsFor(kTechniques[0])),
                               renderLdr(scene, settingsFor(kTechniques[0])), 2);
  EXPECT_GT(d.fractionOver, 0.02);
}

// Eight influences: RiggedSimple with JOINTS_1 and WEIGHTS_1 repeating the first set, so each
// joint's weight counts twice and the sum halves it back: the same pose as four influences, which a
// shader that read only the first set (at half weight) or summed without the second would miss.
TEST_F(AnimationGLTest, EightInfluencesBlendBothSets) {
  const char* model = "gltf/RiggedSimple/glTF-Embedded/RiggedSimple.gltf";
  nlohmann::json j = nlohmann::json::parse(std::ifstream(testData(model)));
  auto& attributes = j["meshes"][0]["primitives"][0]["attributes"];
  attributes["JOINTS_1"] = attributes["JOINTS_0"];
  attributes["WEIGHTS_1"] = attributes["WEIGHTS_0"];
  const auto file = freshFolder("animation-eight") / "RiggedSimple8.gltf";
  std::ofstream(file) << j.dump();
  Scene eight = loadGltf(file), four = loadGltf(testData(model));
  ASSERT_EQ(eight.meshes[0].primitives[0].influenceSets, 2);
  for (Scene* s : {&eight, &four}) {
    addTestLights(*s);
    animate(*s, 1.0f);
  }
  const Camera camera = framing(referencePosed(four, 1.0));
  for (const Technique& t : {kTechniques[0], kTechniques[3]}) {
    expectSameImage(framed(eight, camera), framed(four, camera), t, "eight influences");
    expectSameImage(framed(eight, camera), framed(referencePosed(eight, 1.0), camera), t,
                    "eight influences, reference");
  }
}

// SimpleMorph's two targets at weights 0, 0.5 and 1: positions moved by w·Δ, flat normals from the
// moved corners.
TEST_F(AnimationGLTest, MorphTargetsAtZeroHalfAndOne) {
  Scene scene = loadGltf(testData("gltf/SimpleMorph/glTF-Embedded/SimpleMorph.gltf"));
  addTestLights(scene);
  scene.animation.playing = {false};
  for (const float w : {0.0f, 0.5f, 1.0f}) {
    scene.hierarchy.nodes[0].rest.weights = {w, 1.0f - w};
    animate(scene, 0.0f);
    ASSERT_EQ(scene.instances[0].pose->weights, (std::vector<float>{w, 1.0f - w}));
    Scene reference = referencePosed(scene, 0.0);
    Scene posed = framed(scene, framing(reference));
    reference = framed(reference, *posed.camera);
    for (const Technique& t : {kTechniques[0], kTechniques[3]})
      expectSameImage(posed, reference, t, "morph " + std::to_string(w));
  }
}

// The pixel rectangle that the bounds of an instance cover from this camera, a pixel wider.
struct Rect {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  bool holds(int x, int y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};
Rect covered(const Scene& scene, std::size_t instance, const Camera& camera, int w, int h) {
  const MeshInstance& i = scene.instances[instance];
  const Bounds b = i.bounds(scene.meshes[static_cast<std::size_t>(i.mesh)]).transformed(i.world);
  const glm::dmat4 clip =
      glm::dmat4(camera.projection(static_cast<float>(w) / static_cast<float>(h))) * camera.view();
  Rect r;
  for (int c = 0; c < 8; ++c) {
    const glm::dvec4 p = clip * glm::dvec4(c & 1 ? b.max.x : b.min.x, c & 2 ? b.max.y : b.min.y,
                                           c & 4 ? b.max.z : b.min.z, 1.0);
    const double x = (p.x / p.w * 0.5 + 0.5) * w, y = (0.5 - p.y / p.w * 0.5) * h;
    r.x0 = std::min(r.x0, static_cast<int>(std::floor(x)) - 1);
    r.x1 = std::max(r.x1, static_cast<int>(std::ceil(x)) + 1);
    r.y0 = std::min(r.y0, static_cast<int>(std::floor(y)) - 1);
    r.y1 = std::max(r.y1, static_cast<int>(std::ceil(y)) + 1);
  }
  return r;
}

// BoxAnimated's inner box moves and turns while its outer box stays: two frames of the sequence
// differ, and only where the moving box is in one frame or the other.
TEST_F(AnimationGLTest, ASequenceChangesWhereTheNodeMovesAndNowhereElse) {
  Scene scene = loadGltf(testData("gltf/BoxAnimated/glTF-Embedded/BoxAnimated.gltf"));
  addTestLights(scene);
  RenderSettings s = exactSettings(160, 120);
  s.hdrFormat = 0;  // what render writes
  animate(scene, 0.0f);
  const Camera camera = framing(scene);
  scene.camera = camera;
  Renderer renderer(scene, s);  // one renderer for the sequence, as `render --frames` runs it
  std::vector<LdrImage> frames;
  std::vector<Rect> moving;
  // the instance whose node an animation moves (the other, the outer box, is still)
  std::size_t mover = 0;
  for (const Attachment& a : scene.hierarchy.attachments)
    if (a.kind == Attachment::Kind::Instance &&
        scene.hierarchy.nodes[static_cast<std::size_t>(a.node)].moves)
      mover = static_cast<std::size_t>(a.index);
  for (const float t : {0.5f, 1.8f}) {
    animate(scene, t);
    renderer.render();
    frames.push_back(renderer.readLdr());
    moving.push_back(covered(scene, mover, camera, s.width, s.height));
  }
  int changed = 0, stray = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const std::uint8_t *a = frames[0].at(x, y), *b = frames[1].at(x, y);
      const bool differs = a[0] != b[0] || a[1] != b[1] || a[2] != b[2];
      if (!differs) continue;
      ++changed;
      if (!moving[0].holds(x, y) && !moving[1].holds(x, y)) ++stray;
    }
  EXPECT_GT(changed, 100);
  EXPECT_EQ(stray, 0);
}

}  // namespace
}  // namespace illum::test
