#include "scene/GltfLoader.hpp"

#include "scene/GltfAnimation.hpp"
#include "scene/GltfConvert.hpp"
#include "scene/GltfFiles.hpp"
#include "scene/GltfMesh.hpp"
#include "scene/GltfSchema.hpp"
#include "scene/InputFile.hpp"
#include "scene/Pose.hpp"
#include "scene/StrictJson.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"
#include "util/Paths.hpp"

#include <tiny_gltf.h>
#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>
#include <map>

namespace illum {

namespace {

bool isBinary(const std::string& bytes) {
  if (bytes.size() < 4 || bytes.compare(0, 4, "glTF") != 0) return false;
  if (bytes.size() >= 8 && bytes[4] != 2)
    throw Error("GLB version " + std::to_string(static_cast<unsigned char>(bytes[4])) +
                " is not supported (glTF 2.0 only)");
  return true;
}

tinygltf::Model parse(const std::filesystem::path& file, SceneLoad& load) {
  const std::string bytes = readInputFile(file, limits::kFileBytes);
  if (bytes.empty()) throw Error("the file is empty");
  load.budget.bytes(bytes.size(), "'" + file.string() + "'");
  load.inputs.push_back(canonicalPath(file));
  const bool binary = isBinary(bytes);
  const std::string text = gltfJson(bytes, binary);
  const nlohmann::json root =
      text.empty() ? nlohmann::json() : parseStrictJson(text);  // a broken GLB: tinygltf says how
  if (!text.empty()) checkGltfSchema(root);
  tinygltf::TinyGLTF loader;
  GltfFiles files(file, root, load.budget, load.inputs);
  files.install(loader);
  tinygltf::Model model;
  std::string err, warn;
  const std::string base =
      canonicalPath(file).parent_path().string();  // a linked file's URIs are the target's
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, data,
                                                       static_cast<unsigned>(bytes.size()), base)
                         : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(),
                                                      static_cast<unsigned>(bytes.size()), base);
  if (!files.refusal().empty()) throw Error(files.refusal());
  if (!warn.empty()) log::warn("{}: {}", file.string(), oneLine(warn));
  if (!ok) throw Error(err.empty() ? "not a valid glTF 2.0 file" : oneLine(err));
  if (!model.asset.version.empty() && model.asset.version.rfind("2.", 0) != 0)
    throw Error("glTF version " + model.asset.version + " is not supported (2.x only)");
  for (const auto& ext : model.extensionsRequired)
    if (ext != "KHR_lights_punctual" && ext != "KHR_texture_transform" &&
        ext != "KHR_materials_emissive_strength")
      throw Error("requires extension " + ext + ", which illum does not support");
  return model;
}

// Walks the node hierarchy depth first, without recursion (a hierarchy 10,000 deep is a valid
// file), numbering the nodes it visits in Scene::hierarchy (parents first).
struct Traversal {
  const tinygltf::Model& model;
  Scene& scene;
  SceneBudget& budget;
  std::vector<int> meshSlot =
      std::vector<int>(model.meshes.size(), -1);  // glTF mesh -> Scene::meshes, on first use
  std::vector<int> parent =
      std::vector<int>(model.nodes.size(), -2);                      // -2: not visited, -1: a root
  std::vector<int> slot = std::vector<int>(model.nodes.size(), -1);  // -> Hierarchy::nodes
  const std::vector<bool> animated = animatedNodes(model);
  std::vector<int> skinOf{};  // per Scene::instances: the glTF skin, or -1

  bool isAncestor(int node, int of) const {
    for (int n = of; n >= 0; n = parent[n])
      if (n == node) return true;
    return false;
  }

  // The node as posing sees it: its rest transform and morph weights.
  Node restNode(int index, int parentSlot, const std::string& where) const {
    const auto& node = model.nodes[static_cast<std::size_t>(index)];
    Node n;
    n.parent = parentSlot;
    n.moves =
        (parentSlot >= 0 && scene.hierarchy.nodes[static_cast<std::size_t>(parentSlot)].moves) ||
        animated[static_cast<std::size_t>(index)];
    if (node.matrix.size() == 16) {
      glm::dmat4 m;
      std::copy(node.matrix.begin(), node.matrix.end(), glm::value_ptr(m));
      n.matrix = m;
    }
    if (node.translation.size() == 3)
      n.rest.translation = {node.translation[0], node.translation[1], node.translation[2]};
    if (node.scale.size() == 3) n.rest.scale = {node.scale[0], node.scale[1], node.scale[2]};
    if (node.rotation.size() == 4)
      n.rest.rotation = glm::normalize(
          glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
    if (node.mesh < 0) return n;
    const auto& mesh = model.meshes[static_cast<std::size_t>(node.mesh)];
    const std::size_t targets = mesh.primitives.empty() ? 0 : mesh.primitives[0].targets.size();
    for (const auto& p : mesh.primitives)
      if (p.targets.size() != targets)
        throw Error(where + ": the primitives of its mesh have different numbers of morph targets");
    const auto& weights = !node.weights.empty() ? node.weights : mesh.weights;
    if (!weights.empty() && weights.size() != targets)
      throw Error(where + ": " + std::to_string(weights.size()) + " morph weights for " +
                  std::to_string(targets) + " morph targets");
    n.rest.weights.assign(targets, 0.0f);
    for (std::size_t i = 0; i < weights.size(); ++i) {
      if (!std::isfinite(weights[i])) throw Error(where + ": a morph weight is not finite");
      n.rest.weights[i] = static_cast<float>(weights[i]);
    }
    return n;
  }

  void attach(Attachment::Kind kind, std::size_t index, int node) {
    scene.hierarchy.attachments.push_back({kind, static_cast<int>(index), node});
  }

  void enter(int index, int parentSlot) {
    const auto& node = model.nodes[index];
    const std::string where = "node " + std::to_string(index);
    if (node.mesh >= static_cast<int>(model.meshes.size()) || node.mesh < -1)
      throw Error(where + " refers to mesh " + std::to_string(node.mesh) +
                  ", which does not exist");
    if (node.skin >= static_cast<int>(model.skins.size()))
      throw Error(where + " refers to a missing skin");
    const int self = slot[index] = static_cast<int>(scene.hierarchy.nodes.size());
    scene.hierarchy.nodes.push_back(restNode(index, parentSlot, where));
    Node& n = scene.hierarchy.nodes.back();
    n.world = (parentSlot >= 0 ? scene.hierarchy.nodes[static_cast<std::size_t>(parentSlot)].world
                               : glm::dmat4(1.0)) *
              (n.matrix ? *n.matrix : n.rest.matrix());
    const glm::mat4 world(n.world);
    // A transform that overflows single precision would put NaN into every pixel it touches.
    for (int c = 0; c < 16; ++c)
      if (!std::isfinite(world[c / 4][c % 4]))
        throw Error(where + ": its transform is not finite in single precision");
    // A zero scale hides a node (glTF animations use it); nearly singular, its normals would be
    // NaN. An animated one is kept, since its scale may grow: GpuScene draws no singular instance.
    if (node.mesh >= 0 && !n.moves && std::abs(glm::determinant(glm::dmat3(world))) < 1e-30) {
      log::warn("{}: its transform is singular (a zero scale); its mesh is not drawn", where);
    } else if (node.mesh >= 0) {
      if (meshSlot[node.mesh] < 0) {
        meshSlot[node.mesh] = static_cast<int>(scene.meshes.size());
        scene.meshes.push_back(
            convertMesh(model, node.mesh, scene.materials, budget, !model.skins.empty()));
      }
      const auto& primitives =
          scene.meshes[static_cast<std::size_t>(meshSlot[node.mesh])].primitives;
      const bool skinned =
          node.skin >= 0 && std::any_of(primitives.begin(), primitives.end(),
                                        [](const auto& p) { return !p.joints.empty(); });
      attach(Attachment::Kind::Instance, scene.instances.size(), self);
      skinOf.push_back(skinned ? node.skin : -1);
      scene.instances.push_back({meshSlot[node.mesh], world});
      if (skinned || !n.rest.weights.empty()) scene.instances.back().pose = Pose{};
    }
    if (node.camera >= static_cast<int>(model.cameras.size()))
      throw Error(where + " refers to a missing camera");
    if (node.camera >= 0) {
      attach(Attachment::Kind::Camera, scene.cameras.size(), self);
      scene.cameras.push_back(convertCamera(model.cameras[node.camera], world, node.camera));
      if (!scene.camera) {
        scene.camera = scene.cameras.back();
        scene.cameraIndex = static_cast<int>(scene.cameras.size()) - 1;
      }
    }
    if (auto light = nodeLight(model, node, index, world)) {
      attach(Attachment::Kind::Light, scene.lights.size(), self);
      scene.lights.push_back(std::move(*light));
    }
  }

  void walk(int root) {
    struct Visit {
      int node, parent;
    };
    std::vector<Visit> stack{{root, -1}};
    while (!stack.empty()) {
      const Visit v = stack.back();
      stack.pop_back();
      if (v.node < 0 || v.node >= static_cast<int>(model.nodes.size()))
        throw Error("a node refers to node " + std::to_string(v.node) + ", which does not exist");
      if (parent[v.node] != -2)
        throw Error("node " + std::to_string(v.node) +
                    (isAncestor(v.node, v.parent)
                         ? " is its own ancestor (cycle in the node hierarchy)"
                         : " has more than one parent"));
      parent[v.node] = v.parent;
      enter(v.node, v.parent >= 0 ? slot[v.parent] : -1);
      const auto& children = model.nodes[v.node].children;
      for (auto c = children.rbegin(); c != children.rend(); ++c)
        stack.push_back({*c, v.node});  // in file order
    }
  }

  // The skins the drawn instances use, and the animations, once every node has its slot; then the
  // hierarchy is kept only where something moves.
  void finish() {
    std::map<int, int> skins;  // glTF skin -> Hierarchy::skins
    for (std::size_t i = 0; i < scene.instances.size(); ++i) {
      if (skinOf[i] < 0) continue;
      auto [it, added] =
          skins.try_emplace(skinOf[i], static_cast<int>(scene.hierarchy.skins.size()));
      if (added) scene.hierarchy.skins.push_back(convertSkin(model, skinOf[i], slot, budget));
      const Skin& skin = scene.hierarchy.skins[static_cast<std::size_t>(it->second)];
      const Mesh& mesh = scene.meshes[static_cast<std::size_t>(scene.instances[i].mesh)];
      for (const auto& p : mesh.primitives)
        if (p.jointBounds.size() > skin.joints.size() + 1)
          throw Error("mesh " + excerpt(mesh.name) + ": JOINTS_n names joint " +
                      std::to_string(p.jointBounds.size() - 2) + ", but skin " +
                      std::to_string(skinOf[i]) + " has " + std::to_string(skin.joints.size()) +
                      " joints");
      scene.instances[i].skin = it->second;
    }
    for (std::size_t a = 0; a < model.animations.size(); ++a)
      scene.animation.clips.push_back(convertAnimation(model, static_cast<int>(a), slot, budget));
    scene.animation.playing.assign(scene.animation.clips.size(), true);
    const bool posed = std::any_of(scene.instances.begin(), scene.instances.end(),
                                   [](const MeshInstance& i) { return i.pose.has_value(); });
    if (!posed && scene.animation.clips.empty()) scene.hierarchy = {};
  }
};

}  // namespace

Scene loadGltf(const std::filesystem::path& file, const LoadOptions& options) {
  SceneLoad load{options, {}, {}};
  Scene scene = loadGltf(file, load);
  scene.inputs = std::move(load.inputs);
  checkSceneCost(scene);
  return scene;
}

Scene loadGltf(const std::filesystem::path& file, SceneLoad& load) {
  try {
    const tinygltf::Model model = parse(file, load);
    Scene scene;
    scene.source = file.string();
    if (model.scenes.empty()) throw Error("the file has no scene");
    const int sceneIndex = model.defaultScene < 0 ? 0 : model.defaultScene;
    if (sceneIndex >= static_cast<int>(model.scenes.size()))
      throw Error("default scene " + std::to_string(sceneIndex) + " does not exist");
    for (std::size_t i = 0; i < model.materials.size(); ++i)
      scene.materials.push_back(convertMaterial(model, static_cast<int>(i)));
    scene.textures = convertTextures(model, scene.materials, load.options.pixels);
    const auto& gltfScene = model.scenes[sceneIndex];
    scene.ambient = sceneAmbient(gltfScene);
    Traversal traversal{model, scene, load.budget};
    for (int root : gltfScene.nodes) traversal.walk(root);
    traversal.finish();
    poseHierarchy(scene, 0.0);
    return scene;
  } catch (const Error& e) {
    throw errorOf(file, e.what());
  }
}

}  // namespace illum
