#include "scene/GltfLoader.hpp"

#include "scene/GltfAccessor.hpp"
#include "scene/GltfConvert.hpp"
#include "scene/GltfFiles.hpp"
#include "scene/GltfSchema.hpp"
#include "scene/PrimitiveBuilder.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"

#include <fstream>
#include <functional>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

namespace illum {

namespace {

const char* modeName(int mode) {
  static const char* names[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP", "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
  return mode >= 0 && mode < 7 ? names[mode] : "unknown mode";
}

// A GLB starts with "glTF" and a version; only version 2 (glTF 2.0) is read.
bool isBinary(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char header[8] = {};
  in.read(header, 8);
  if (in.gcount() < 4 || std::string(header, 4) != "glTF") return false;
  if (in.gcount() == 8 && header[4] != 2)
    throw Error("GLB version " + std::to_string(static_cast<unsigned char>(header[4])) + " is not supported (glTF 2.0 only)");
  return true;
}

tinygltf::Model parse(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw Error("cannot read '" + file.string() + "': no such file");
  const bool binary = isBinary(file);
  checkGltfSchema(gltfJson(file, binary));
  tinygltf::TinyGLTF loader;
  useSafeFileCallbacks(loader);
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, file.string())
                                 : loader.LoadASCIIFromFile(&model, &err, &warn, file.string());
  if (!warn.empty()) log::warn("{}: {}", file.string(), warn.substr(0, warn.find_last_not_of("\n") + 1));
  if (!ok) throw Error(err.empty() ? "not a valid glTF 2.0 file" : err.substr(0, err.find_last_not_of("\n") + 1));
  if (!model.asset.version.empty() && model.asset.version.rfind("2.", 0) != 0)
    throw Error("glTF version " + model.asset.version + " is not supported (2.x only)");
  for (const auto& ext : model.extensionsRequired)
    if (ext != "KHR_lights_punctual") throw Error("requires extension " + ext + ", which illum does not support");
  return model;
}

glm::mat4 localTransform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    glm::dmat4 m;
    std::copy(node.matrix.begin(), node.matrix.end(), glm::value_ptr(m));
    return glm::mat4(m);
  }
  glm::dvec3 t(0.0), s(1.0);
  glm::dquat r(1.0, 0.0, 0.0, 0.0);
  if (node.translation.size() == 3) t = {node.translation[0], node.translation[1], node.translation[2]};
  if (node.scale.size() == 3) s = {node.scale[0], node.scale[1], node.scale[2]};
  if (node.rotation.size() == 4) r = glm::normalize(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
  return glm::mat4(glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s));
}

Mesh convertMesh(const tinygltf::Model& model, int index) {
  const auto& src = model.meshes[index];
  Mesh mesh{src.name.empty() ? "mesh " + std::to_string(index) : src.name, {}};
  for (std::size_t p = 0; p < src.primitives.size(); ++p) {
    const auto& prim = src.primitives[p];
    const std::string where = "mesh '" + mesh.name + "' primitive " + std::to_string(p);
    auto attribute = [&](const char* name) { auto it = prim.attributes.find(name); return it == prim.attributes.end() ? -1 : it->second; };
    if (prim.mode < 4 && prim.mode >= 0) {
      log::warn("{}: {} primitives are not drawn (triangles, strips and fans only)", where, modeName(prim.mode));
      continue;
    }
    if (prim.mode > 6 || prim.mode < 0) throw Error(where + ": unknown primitive mode " + std::to_string(prim.mode));
    if (attribute("POSITION") < 0) throw Error(where + ": no POSITION attribute");
    if (prim.material >= static_cast<int>(model.materials.size())) throw Error(where + ": material index out of range");
    try {
      PrimitiveInput in;
      in.mode = prim.mode;
      in.positions = readFloats(model, attribute("POSITION"), 3);
      const std::size_t n = in.positions.size() / 3;
      auto sized = [&](std::vector<float> v, int c, const char* name) {
        if (v.size() != n * c) throw Error(std::string(name) + " has a different count than POSITION");
        return v;
      };
      if (attribute("NORMAL") >= 0) in.normals = sized(readFloats(model, attribute("NORMAL"), 3), 3, "NORMAL");
      if (attribute("TEXCOORD_0") >= 0) in.texcoords = sized(readFloats(model, attribute("TEXCOORD_0"), 2), 2, "TEXCOORD_0");
      if (prim.indices >= 0) in.indices = readIndices(model, prim.indices);
      Primitive out;
      out.material = prim.material;
      BuildReport report;
      buildPrimitive(in, out, report);
      if (report.droppedTriangles > 0)
        log::warn("{}: dropped {} triangles with out-of-range indices or non-finite positions", where, report.droppedTriangles);
      if (report.repairedNormals > 0) log::warn("{}: replaced {} zero-length or non-finite normals", where, report.repairedNormals);
      if (out.indices.empty() && report.droppedTriangles > 0)
        throw Error("all " + std::to_string(report.droppedTriangles) + " triangles have out-of-range indices or non-finite positions");
      if (!out.indices.empty()) mesh.primitives.push_back(std::move(out));
    } catch (const Error& e) {
      throw Error(where + ": " + e.what());
    }
  }
  return mesh;
}

struct Traversal {
  const tinygltf::Model& model;
  Scene& scene;
  std::vector<int> meshSlot;  // glTF mesh -> Scene::meshes index, converted on first use
  std::vector<bool> onPath;   // cycle detection
  std::vector<bool> visited;

  void visit(int index, const glm::mat4& parent) {
    if (index < 0 || index >= static_cast<int>(model.nodes.size()))
      throw Error("a node refers to node " + std::to_string(index) + ", which does not exist");
    if (onPath[index]) throw Error("node " + std::to_string(index) + " is its own ancestor (cycle in the node hierarchy)");
    if (visited[index]) throw Error("node " + std::to_string(index) + " has more than one parent");
    onPath[index] = visited[index] = true;
    const auto& node = model.nodes[index];
    const glm::mat4 world = parent * localTransform(node);
    if (node.mesh >= static_cast<int>(model.meshes.size()) || node.mesh < -1)
      throw Error("node " + std::to_string(index) + " refers to mesh " + std::to_string(node.mesh) + ", which does not exist");
    if (node.mesh >= 0) {
      if (meshSlot[node.mesh] < 0) {
        meshSlot[node.mesh] = static_cast<int>(scene.meshes.size());
        scene.meshes.push_back(convertMesh(model, node.mesh));
      }
      scene.instances.push_back({meshSlot[node.mesh], world});
    }
    if (node.camera >= static_cast<int>(model.cameras.size()))
      throw Error("node " + std::to_string(index) + " refers to a missing camera");
    if (node.camera >= 0 && !scene.camera) scene.camera = convertCamera(model.cameras[node.camera], world, node.camera);
    if (auto light = nodeLight(model, node, index, world)) scene.lights.push_back(std::move(*light));
    for (int child : node.children) visit(child, world);
    onPath[index] = false;
  }
};

}  // namespace

Scene loadGltf(const std::filesystem::path& file) {
  try {
    const tinygltf::Model model = parse(file);
    Scene scene;
    scene.source = file.string();
    if (model.scenes.empty()) throw Error("the file has no scene");
    const int sceneIndex = model.defaultScene < 0 ? 0 : model.defaultScene;
    if (sceneIndex >= static_cast<int>(model.scenes.size()))
      throw Error("default scene " + std::to_string(sceneIndex) + " does not exist");
    for (std::size_t i = 0; i < model.materials.size(); ++i) scene.materials.push_back(convertMaterial(model, static_cast<int>(i)));
    scene.textures = convertTextures(model);
    for (auto& m : scene.materials)
      if (m.alphaMode == AlphaMode::Blend) log::warn("material '{}': alphaMode BLEND is drawn opaque", m.name);
    const auto& gltfScene = model.scenes[sceneIndex];
    scene.ambient = sceneAmbient(gltfScene);
    Traversal walk{model, scene, std::vector<int>(model.meshes.size(), -1), std::vector<bool>(model.nodes.size()),
                   std::vector<bool>(model.nodes.size())};
    for (int root : gltfScene.nodes) walk.visit(root, glm::mat4(1.0f));
    return scene;
  } catch (const Error& e) {
    throw Error(file.string() + ": " + e.what());
  }
}

}  // namespace illum
