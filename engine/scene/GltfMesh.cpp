#include "scene/GltfMesh.hpp"

#include "scene/GltfAccessor.hpp"
#include "scene/PrimitiveBuilder.hpp"
#include "scene/Tangents.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"
#include "util/Printable.hpp"

#include <tiny_gltf.h>
#include <algorithm>
#include <map>

namespace illum {

namespace {

const char* modeName(int mode) {
  static const char* names[] = {"POINTS",    "LINES",          "LINE_LOOP",   "LINE_STRIP",
                                "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
  return mode >= 0 && mode < 7 ? names[mode] : "unknown mode";
}

// A GLB starts with "glTF" and a version; only version 2 (glTF 2.0) is read.
constexpr const char* kAttributesRead[] = {"POSITION",   "NORMAL",   "TANGENT",  "TEXCOORD_0",
                                           "TEXCOORD_1", "COLOR_0",  "JOINTS_0", "WEIGHTS_0",
                                           "JOINTS_1",   "WEIGHTS_1"};
constexpr const char* kTargetAttributes[] = {"POSITION", "NORMAL", "TANGENT"};

// An accessor's declared count (0 for a missing one, which is reported where it is read).
std::uint64_t countOf(const tinygltf::Model& model, int accessor) {
  return accessor >= 0 && accessor < static_cast<int>(model.accessors.size())
             ? model.accessors[accessor].count
             : 0;
}

// Vertices and triangles are charged from the accessors' counts before anything is read, the
// other attributes must have POSITION's count (glTF 3.7.2.1), and the zeros of accessors with no
// bufferView are charged too.
void charge(const tinygltf::Model& model, const tinygltf::Primitive& prim, int positions,
            SceneBudget& budget) {
  budget.vertices(countOf(model, positions), "vertices");
  const std::uint64_t corners = countOf(model, prim.indices >= 0 ? prim.indices : positions);
  budget.triangles(prim.mode == TINYGLTF_MODE_TRIANGLES ? corners / 3 : corners, "triangles");
  std::vector<int> read{prim.indices};
  const auto attributes = [&](const std::map<std::string, int>& of, const std::string& where) {
    for (const auto& [name, accessor] : of) {
      if (countOf(model, accessor) != countOf(model, positions))
        throw Error(where + name + " has a different count than POSITION");
      read.push_back(accessor);
    }
  };
  std::map<std::string, int> used;
  for (const char* name : kAttributesRead)
    if (auto it = prim.attributes.find(name); it != prim.attributes.end()) used.insert(*it);
  attributes(used, "");
  if (prim.targets.size() > limits::kMorphTargets)
    throw Error(std::to_string(prim.targets.size()) + " morph targets, over the limit of " +
                std::to_string(limits::kMorphTargets));
  // Without normals every corner is a vertex of its own (flat normals), and so are its deltas.
  const bool flat = prim.attributes.find("NORMAL") == prim.attributes.end();
  for (std::size_t t = 0; t < prim.targets.size(); ++t) {
    budget.morphVertices(flat ? 3 * (prim.mode == TINYGLTF_MODE_TRIANGLES ? corners / 3 : corners)
                              : countOf(model, positions),
                         "morph target vertices");
    attributes(prim.targets[t], "morph target " + std::to_string(t) + " ");
  }
  for (const int a : read)
    if (a >= 0 && a < static_cast<int>(model.accessors.size()) &&
        model.accessors[a].bufferView < 0) {
      const auto& accessor = model.accessors[a];
      const std::uint64_t components =
          std::max(1, tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type)));
      const std::uint64_t count = std::min<std::uint64_t>(accessor.count, 1ull << 40);  // no wrap
      budget.zeroFilled(count * components * 4,
                        "accessor " + std::to_string(a) + " (no bufferView: zeros)");
    }
}

// The accessor formats glTF 2.0 allows for each attribute illum reads (3.7.2.1; illum does not
// claim KHR_mesh_quantization): a non-normalized byte colour has no meaning there.
void checkAttributeFormat(const tinygltf::Model& model, const std::string& name, int accessor,
                          bool target = false) {
  if (accessor < 0 || accessor >= static_cast<int>(model.accessors.size())) return;
  const auto& a = model.accessors[accessor];
  const bool isFloat = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
  const bool unorm = a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                      a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  const bool texcoord = name.rfind("TEXCOORD_", 0) == 0, color = name == "COLOR_0";
  const bool weights = name.rfind("WEIGHTS_", 0) == 0, joints = name.rfind("JOINTS_", 0) == 0;
  if (joints) {
    if (a.type != TINYGLTF_TYPE_VEC4 || a.normalized ||
        (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
         a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT))
      throw Error(name + " (accessor " + std::to_string(accessor) +
                  ") must be VEC4 of unsigned bytes or shorts (glTF 2.0)");
    return;
  }
  const bool ok = (isFloat && !a.normalized) || ((texcoord || color || weights) && unorm);
  const int type = a.type;
  const bool vec4 = (name == "TANGENT" && !target) || weights;
  const bool typeOk = vec4       ? type == TINYGLTF_TYPE_VEC4
                      : texcoord ? type == TINYGLTF_TYPE_VEC2
                      : color    ? type == TINYGLTF_TYPE_VEC3 || type == TINYGLTF_TYPE_VEC4
                                 : type == TINYGLTF_TYPE_VEC3;
  if (!ok || !typeOk)
    throw Error(name + " (accessor " + std::to_string(accessor) + ") must be " +
                (vec4       ? "VEC4"
                 : texcoord ? "VEC2"
                 : color    ? "VEC3 or VEC4"
                            : "VEC3") +
                (texcoord || color || weights
                     ? " of floats or of normalized unsigned bytes or shorts"
                     : " of floats") +
                " (glTF 2.0)");
}

// COLOR_0 as RGBA: a VEC3 colour is opaque.
std::vector<float> readColors(const tinygltf::Model& model, int accessor) {
  if (accessor >= static_cast<int>(model.accessors.size()) ||
      model.accessors[accessor].type != TINYGLTF_TYPE_VEC3)
    return readFloats(model, accessor, 4);
  const std::vector<float> rgb = readFloats(model, accessor, 3);
  std::vector<float> rgba;
  rgba.reserve(rgb.size() / 3 * 4);
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3)
    rgba.insert(rgba.end(), {rgb[i], rgb[i + 1], rgb[i + 2], 1.0f});
  return rgba;
}

int attributeOf(const std::map<std::string, int>& attributes, const std::string& name) {
  const auto it = attributes.find(name);
  return it == attributes.end() ? -1 : it->second;
}

// JOINTS_0 and WEIGHTS_0, then JOINTS_1 and WEIGHTS_1 where given too: four and eight influences.
void readSkin(const tinygltf::Model& model, const tinygltf::Primitive& prim, PrimitiveInput& in) {
  for (const char* set : {"0", "1"}) {
    const int joints = attributeOf(prim.attributes, std::string("JOINTS_") + set),
              weights = attributeOf(prim.attributes, std::string("WEIGHTS_") + set);
    if ((joints < 0) != (weights < 0))
      throw Error(std::string(joints < 0 ? "WEIGHTS_" : "JOINTS_") + set + " without " +
                  (joints < 0 ? "JOINTS_" : "WEIGHTS_") + set);
    if (joints < 0) return;
    in.joints.push_back(readFloats(model, joints, 4));
    in.weights.push_back(readFloats(model, weights, 4));
  }
}

void readTargets(const tinygltf::Model& model, const tinygltf::Primitive& prim,
                 PrimitiveInput& in) {
  for (std::size_t t = 0; t < prim.targets.size(); ++t) {
    auto& target = in.targets.emplace_back();
    for (const char* name : kTargetAttributes) {
      const int accessor = attributeOf(prim.targets[t], name);
      if (accessor < 0) continue;
      try {
        checkAttributeFormat(model, name, accessor, true);
      } catch (const Error& e) {
        throw Error("morph target " + std::to_string(t) + ": " + e.what());
      }
      (name == std::string("POSITION") ? target.positions
       : name == std::string("NORMAL") ? target.normals
                                       : target.tangents) = readFloats(model, accessor, 3);
    }
  }
}

}  // namespace

Mesh convertMesh(const tinygltf::Model& model, int index, const std::vector<Material>& materials,
                 SceneBudget& budget, bool skinned) {
  const auto& src = model.meshes[index];
  Mesh mesh{src.name.empty() ? "mesh " + std::to_string(index) : src.name, {}};
  for (std::size_t p = 0; p < src.primitives.size(); ++p) {
    const auto& prim = src.primitives[p];
    const std::string where = "mesh " + excerpt(mesh.name) + " primitive " + std::to_string(p);
    auto attribute = [&](const char* name) {
      auto it = prim.attributes.find(name);
      return it == prim.attributes.end() ? -1 : it->second;
    };
    if (prim.mode < 4 && prim.mode >= 0) {
      log::warn("{}: {} primitives are not drawn (triangles, strips and fans only)", where,
                modeName(prim.mode));
      continue;
    }
    if (prim.mode > 6 || prim.mode < 0)
      throw Error(where + ": unknown primitive mode " + std::to_string(prim.mode));
    if (attribute("POSITION") < 0) throw Error(where + ": no POSITION attribute");
    if (prim.material >= static_cast<int>(model.materials.size()))
      throw Error(where + ": material index out of range");
    try {
      for (const char* name : kAttributesRead) checkAttributeFormat(model, name, attribute(name));
      charge(model, prim, attribute("POSITION"), budget);
      PrimitiveInput in;
      in.mode = prim.mode;
      in.positions = readFloats(model, attribute("POSITION"), 3);
      auto sized = [&](const char* name, int components) {
        return readFloats(model, attribute(name), components);
      };
      if (attribute("NORMAL") >= 0) in.normals = sized("NORMAL", 3);
      if (attribute("TEXCOORD_0") >= 0) in.texcoords = sized("TEXCOORD_0", 2);
      if (attribute("COLOR_0") >= 0) in.colors = readColors(model, attribute("COLOR_0"));
      const Material& material = prim.material >= 0 ? materials[prim.material] : Material{};
      const auto slots = material.textureSlots();
      const bool secondSet = std::any_of(slots.begin(), slots.end(),
                                         [](const auto& s) { return s.slot->texCoord == 1; });
      if (secondSet && attribute("TEXCOORD_1") >= 0) in.texcoords1 = sized("TEXCOORD_1", 2);
      // Tangents only serve a normal map, and only with the UVs that orient it; given ones count
      // only with given normals (glTF 3.7.2.1).
      // A texture whose UV set the primitive lacks is not drawn there (GpuScene), and says so.
      for (const auto& [slot, t, srgb] : slots)
        if (t->used() && (t->texCoord == 1 ? in.texcoords1 : in.texcoords).empty())
          log::warn("{}: no TEXCOORD_{} for its material's {} texture; the texture is ignored here",
                    where, t->texCoord, slot);
      const TextureSlot& map = material.normalTexture;
      const bool normalMapped =
          map.used() && !(map.texCoord == 1 ? in.texcoords1 : in.texcoords).empty();
      if (normalMapped && attribute("TANGENT") >= 0 && !in.normals.empty())
        in.tangents = sized("TANGENT", 4);
      if (prim.indices >= 0) in.indices = readIndices(model, prim.indices);
      if (skinned) readSkin(model, prim, in);
      readTargets(model, prim, in);
      Primitive out;
      out.material = prim.material;
      BuildReport report;
      buildPrimitive(in, out, report);
      if (normalMapped && out.tangents.empty()) generateTangents(out, map.texCoord);
      if (report.droppedTriangles > 0)
        log::warn("{}: dropped {} triangles with out-of-range indices or non-finite positions",
                  where, report.droppedTriangles);
      if (report.repairedNormals > 0)
        log::warn("{}: replaced {} zero-length or non-finite normals", where,
                  report.repairedNormals);
      if (report.unweighted > 0)
        log::warn("{}: {} vertices have skin weights summing to 0; they stay unskinned", where,
                  report.unweighted);
      if (out.indices.empty() && report.droppedTriangles > 0)
        throw Error("all " + std::to_string(report.droppedTriangles) +
                    " triangles have out-of-range indices or non-finite positions");
      if (!out.indices.empty()) mesh.primitives.push_back(std::move(out));
    } catch (const Error& e) {
      throw Error(where + ": " + e.what());
    }
  }
  return mesh;
}

}  // namespace illum
