#include "scene/GltfSchema.hpp"

#include "util/Errors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <vector>

namespace illum {

namespace {

using nlohmann::json;

// Index: a reference or enumerant, held as an int by tinygltf (so 2^32 + 1 would wrap to 1); Size:
// a byte count or offset, held as a size_t.
enum class Kind {
  Index,
  Size,
  Number,
  NonNegative,
  Positive,
  String,
  Bool,
  Object,
  Numbers,
  Vec3,
  Vec4,
  Mat4,
  Indices,
  IndexMap,
  ObjectArray,
  TextureInfo
};

// A property's kind, and for a string the values glTF defines (case matters: "blend" is not
// "BLEND").
struct Rule {
  Kind kind;
  std::vector<std::string> allowed;
  Rule(Kind k, std::vector<std::string> values = {}) : kind(k), allowed(std::move(values)) {}
};

// Per top-level array: the properties of its elements that illum reads, and their rules.
using Shape = std::map<std::string, Rule>;
const std::map<std::string, Shape>& shapes() {
  static const std::map<std::string, Shape> table = {
      {"accessors",
       {{"bufferView", Kind::Index},
        {"byteOffset", Kind::Size},
        {"componentType", Kind::Index},
        {"normalized", Kind::Bool},
        {"count", Kind::Size},
        {"type", {Kind::String, {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"}}},
        {"max", Kind::Numbers},
        {"min", Kind::Numbers},
        {"sparse", Kind::Object}}},
      {"bufferViews",
       {{"buffer", Kind::Index},
        {"byteOffset", Kind::Size},
        {"byteLength", Kind::Size},
        {"byteStride", Kind::Size},
        {"target", Kind::Index}}},
      {"buffers", {{"byteLength", Kind::Size}, {"uri", Kind::String}}},
      {"cameras",
       {{"type", {Kind::String, {"perspective", "orthographic"}}},
        {"perspective", Kind::Object},
        {"orthographic", Kind::Object}}},
      {"images", {{"uri", Kind::String}, {"bufferView", Kind::Index}, {"mimeType", Kind::String}}},
      {"materials",
       {{"pbrMetallicRoughness", Kind::Object},
        {"emissiveFactor", Kind::Vec3},
        {"emissiveTexture", Kind::TextureInfo},
        {"normalTexture", Kind::TextureInfo},
        {"occlusionTexture", Kind::TextureInfo},
        {"alphaMode", {Kind::String, {"OPAQUE", "MASK", "BLEND"}}},
        {"alphaCutoff", Kind::NonNegative},
        {"doubleSided", Kind::Bool}}},
      {"meshes", {{"primitives", Kind::ObjectArray}, {"weights", Kind::Numbers}}},
      {"nodes",
       {{"camera", Kind::Index},
        {"mesh", Kind::Index},
        {"skin", Kind::Index},
        {"children", Kind::Indices},
        {"matrix", Kind::Mat4},
        {"rotation", Kind::Vec4},
        {"scale", Kind::Vec3},
        {"translation", Kind::Vec3},
        {"extensions", Kind::Object}}},
      {"samplers",
       {{"magFilter", Kind::Index},
        {"minFilter", Kind::Index},
        {"wrapS", Kind::Index},
        {"wrapT", Kind::Index}}},
      {"scenes", {{"nodes", Kind::Indices}}},
      {"textures", {{"sampler", Kind::Index}, {"source", Kind::Index}}},
      {"animations", {}},
      {"skins", {}},
  };
  return table;
}

const Shape kPrimitive = {{"attributes", Kind::IndexMap},
                          {"indices", Kind::Index},
                          {"material", Kind::Index},
                          {"mode", Kind::Index},
                          {"targets", Kind::ObjectArray}};
const Shape kPbr = {{"baseColorFactor", Kind::Vec4},
                    {"metallicFactor", Kind::Number},
                    {"roughnessFactor", Kind::Number},
                    {"baseColorTexture", Kind::TextureInfo},
                    {"metallicRoughnessTexture", Kind::TextureInfo}};
const Shape kTextureInfo = {{"index", Kind::Index},
                            {"texCoord", Kind::Index},
                            {"scale", Kind::Number},
                            {"strength", Kind::Number}};
const Shape kPerspective = {{"yfov", Kind::Number},
                            {"znear", Kind::Number},
                            {"zfar", Kind::Number},
                            {"aspectRatio", Kind::Number}};
const Shape kOrthographic = {{"xmag", Kind::Number},
                             {"ymag", Kind::Number},
                             {"znear", Kind::Number},
                             {"zfar", Kind::Number}};
// tinygltf holds sparse.count as an int: an Index, so 2^32 + 1 cannot wrap to 1.
const Shape kSparse = {{"count", Kind::Index}, {"indices", Kind::Object}, {"values", Kind::Object}};
const Shape kSparseView = {
    {"bufferView", Kind::Index}, {"byteOffset", Kind::Size}, {"componentType", Kind::Index}};
// KHR_lights_punctual: the lights of the file, and a node's use of one.
const Shape kLight = {{"type", {Kind::String, {"directional", "point", "spot"}}},
                      {"color", Kind::Vec3},
                      {"intensity", Kind::Number},
                      {"range", Kind::Positive},  // tinygltf reads a 0 as "no range"
                      {"spot", Kind::Object}};
const Shape kSpot = {{"innerConeAngle", Kind::Number}, {"outerConeAngle", Kind::Number}};
const Shape kNodeLight = {{"light", Kind::Index}};
const Shape kAsset = {{"version", Kind::String}, {"minVersion", Kind::String}};

bool isSize(const json& v) {
  return v.is_number_unsigned() || (v.is_number_integer() && v.get<long long>() >= 0);
}
bool isIndex(const json& v) {
  return isSize(v) && v.get<std::uint64_t>() <= std::numeric_limits<int>::max();
}
bool isNumbers(const json& v, std::size_t n) {
  return v.is_array() && (n == 0 || v.size() == n) &&
         std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_number(); });
}

const char* expected(Kind k) {
  switch (k) {
    case Kind::Index: return "an integer in [0, 2147483647]";
    case Kind::Size: return "a non-negative integer";
    case Kind::Number: return "a number";
    case Kind::NonNegative: return "a number >= 0";
    case Kind::Positive: return "a number > 0";
    case Kind::String: return "a string";
    case Kind::Bool: return "a boolean";
    case Kind::Numbers: return "an array of numbers";
    case Kind::Vec3: return "an array of 3 numbers";
    case Kind::Vec4: return "an array of 4 numbers";
    case Kind::Mat4: return "an array of 16 numbers";
    case Kind::Indices: return "an array of integers in [0, 2147483647]";
    case Kind::IndexMap: return "an object whose values are integers in [0, 2147483647]";
    case Kind::ObjectArray: return "an array of objects";
    default: return "an object";
  }
}

void checkObject(const json& object, const Shape& shape, const std::string& where);

void checkValue(const json& v, const Rule& rule, const std::string& where) {
  const Kind kind = rule.kind;
  bool ok = false;
  switch (kind) {
    case Kind::Index: ok = isIndex(v); break;
    case Kind::Size: ok = isSize(v); break;
    case Kind::Number: ok = v.is_number(); break;
    case Kind::NonNegative: ok = v.is_number() && v.get<double>() >= 0.0; break;
    case Kind::Positive: ok = v.is_number() && v.get<double>() > 0.0; break;
    case Kind::String:
      ok = v.is_string() &&
           (rule.allowed.empty() || std::find(rule.allowed.begin(), rule.allowed.end(),
                                              v.get<std::string>()) != rule.allowed.end());
      break;
    case Kind::Bool: ok = v.is_boolean(); break;
    case Kind::Object: ok = v.is_object(); break;
    case Kind::TextureInfo:
      ok = v.is_object();
      if (ok) checkObject(v, kTextureInfo, where);
      break;
    case Kind::Numbers: ok = isNumbers(v, 0); break;
    case Kind::Vec3: ok = isNumbers(v, 3); break;
    case Kind::Vec4: ok = isNumbers(v, 4); break;
    case Kind::Mat4: ok = isNumbers(v, 16); break;
    case Kind::Indices: ok = v.is_array() && std::all_of(v.begin(), v.end(), isIndex); break;
    case Kind::IndexMap: ok = v.is_object() && std::all_of(v.begin(), v.end(), isIndex); break;
    case Kind::ObjectArray:
      ok = v.is_array() &&
           std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_object(); });
      break;
  }
  if (ok) return;
  std::string what = expected(kind);
  if (!rule.allowed.empty()) {
    what = "one of";
    for (const auto& a : rule.allowed) what += " " + a;
  }
  throw Error(where + " must be " + what +
              (v.is_string() ? ", not " + excerpt(v.get<std::string>()) : ""));
}

void checkObject(const json& object, const Shape& shape, const std::string& where) {
  if (object.contains("name") && !object["name"].is_string())
    throw Error(where + ".name must be a string");
  for (const auto& [key, rule] : shape)
    if (object.contains(key)) checkValue(object[key], rule, where + "." + key);
}

// `object[key]`, where it is present, as an object of `shape`.
void checkMember(const json& object, const char* key, const Shape& shape,
                 const std::string& where) {
  if (!object.is_object() || !object.contains(key)) return;
  const std::string at = where.empty() ? std::string(key) : where + "." + key;
  checkValue(object[key], Kind::Object, at);
  checkObject(object[key], shape, at);
}

void checkLightsExtension(const json& root) {
  if (!root.contains("extensions")) return;
  checkValue(root["extensions"], Kind::Object, "extensions");
  const std::string where = "extensions.KHR_lights_punctual";
  if (!root["extensions"].contains("KHR_lights_punctual")) return;
  const json& ext = root["extensions"]["KHR_lights_punctual"];
  checkValue(ext, Kind::Object, where);
  if (!ext.contains("lights")) return;
  checkValue(ext["lights"], Kind::ObjectArray, where + ".lights");
  for (std::size_t i = 0; i < ext["lights"].size(); ++i) {
    const std::string at = where + ".lights[" + std::to_string(i) + "]";
    checkObject(ext["lights"][i], kLight, at);
    checkMember(ext["lights"][i], "spot", kSpot, at);
  }
}

// An image's buffer view must lie inside its buffer: tinygltf hands it to the image decoder
// unchecked (found by fuzzing: stb_image read past the GLB's buffer). Accessors' views are checked
// where they are read (GltfAccessor.cpp).
void checkImageBufferViews(const json& root) {
  if (!root.contains("images") || !root.contains("bufferViews")) return;
  const json empty = json::array();
  const json& buffers = root.contains("buffers") ? root["buffers"] : empty;
  const json& views = root["bufferViews"];
  for (const json& image : root["images"]) {
    if (!image.contains("bufferView")) continue;
    const auto i = image["bufferView"].get<std::uint64_t>();
    const std::string where = "bufferViews[" + std::to_string(i) + "]";
    if (i >= views.size()) throw Error("an image refers to " + where + ", which does not exist");
    const json& view = views[i];
    if (!view.contains("buffer") || !view.contains("byteLength"))
      throw Error(where + " needs a buffer and a byteLength");
    const auto b = view["buffer"].get<std::uint64_t>();
    if (b >= buffers.size())
      throw Error(where + ".buffer refers to buffer " + std::to_string(b) +
                  ", which does not exist");
    const std::uint64_t offset = view.value("byteOffset", std::uint64_t{0}),
                        length = view["byteLength"].get<std::uint64_t>();
    const std::uint64_t size = buffers[b].value("byteLength", std::uint64_t{0});
    if (offset > size || length > size - offset)
      throw Error(where + " (bytes " + std::to_string(offset) + " + " + std::to_string(length) +
                  ") runs past buffer " + std::to_string(b) + " (byteLength " +
                  std::to_string(size) + ")");
  }
}

// Every `extensions` of the file is an object of objects (glTF's extension schema), wherever it
// stands: an extension given as a number would otherwise read as absent. `extras` are the
// application's and are not walked. A path is built only for a message (each container visited
// keeps its parent and its key), so the walk stays linear in the file whatever its keys' lengths.
void checkExtensions(const json& root) {
  struct Visit {
    const json* value;
    int parent;
    const std::string* key;  // in its parent object; null in an array
    std::size_t index;       // in its parent array
  };
  std::vector<Visit> visits{{&root, -1, nullptr, 0}};
  const auto path = [&](int v, const std::string* last) {
    std::vector<std::string> parts;
    if (last) parts.push_back("." + (last->size() <= 80 ? *last : excerpt(*last)));
    for (; v > 0; v = visits[v].parent) {
      const std::string* key = visits[v].key;
      parts.push_back(key ? "." + (key->size() <= 80 ? *key : excerpt(*key))
                          : "[" + std::to_string(visits[v].index) + "]");
    }
    std::string out;
    for (auto p = parts.rbegin(); p != parts.rend(); ++p) out += *p;
    return out.substr(out.starts_with('.') ? 1 : 0);
  };
  std::vector<int> todo{0};
  while (!todo.empty()) {
    const int v = todo.back();
    todo.pop_back();
    const json& value = *visits[v].value;
    if (value.is_array()) {
      for (std::size_t i = 0; i < value.size(); ++i)
        if (value[i].is_structured()) {
          todo.push_back(static_cast<int>(visits.size()));
          visits.push_back({&value[i], v, nullptr, i});
        }
      continue;
    }
    for (auto it = value.begin(); it != value.end(); ++it) {
      const std::string& key = it.key();
      if (key == "extras") continue;
      if (key == "extensions") {
        if (!it->is_object()) throw Error(path(v, &key) + " must be an object");
        for (auto e = it->begin(); e != it->end(); ++e)
          if (!e->is_object())
            throw Error(path(v, &key) + "." + excerpt(e.key()) +
                        " must be an object (a glTF extension's value)");
      }
      if (it->is_structured()) {
        todo.push_back(static_cast<int>(visits.size()));
        visits.push_back({&*it, v, &key, 0});
      }
    }
  }
}

// A node's matrix is a TRS transform (glTF 3.5.3): its last row is 0 0 0 1.
void checkNodeMatrices(const json& root) {
  if (!root.contains("nodes")) return;
  for (std::size_t i = 0; i < root["nodes"].size(); ++i) {
    const json& node = root["nodes"][i];
    if (!node.contains("matrix")) continue;
    const json& m = node["matrix"];  // column-major: the last row is 3, 7, 11, 15
    if (std::abs(m[3].get<double>()) > 1e-6 || std::abs(m[7].get<double>()) > 1e-6 ||
        std::abs(m[11].get<double>()) > 1e-6 || std::abs(m[15].get<double>() - 1.0) > 1e-6)
      throw Error("nodes[" + std::to_string(i) +
                  "].matrix must be an affine TRS transform: its last row (elements 3, 7, 11 and "
                  "15) is " +
                  m[3].dump() + " " + m[7].dump() + " " + m[11].dump() + " " + m[15].dump() +
                  ", not 0 0 0 1");
  }
}

}  // namespace

void checkGltfSchema(const json& root) {
  if (!root.is_object()) throw Error("the glTF JSON must be an object");
  if (root.contains("scene")) checkValue(root["scene"], Kind::Index, "scene");
  checkMember(root, "asset", kAsset, "");
  checkLightsExtension(root);
  for (const auto& [key, shape] : shapes()) {
    if (!root.contains(key)) continue;
    checkValue(root[key], Kind::ObjectArray, key);
    for (std::size_t i = 0; i < root[key].size(); ++i) {
      const std::string where = key + "[" + std::to_string(i) + "]";
      const json& element = root[key][i];
      checkObject(element, shape, where);
      if (key == "meshes" && element.contains("primitives"))
        for (std::size_t p = 0; p < element["primitives"].size(); ++p)
          checkObject(element["primitives"][p], kPrimitive,
                      where + ".primitives[" + std::to_string(p) + "]");
      if (key == "materials") checkMember(element, "pbrMetallicRoughness", kPbr, where);
      if (key == "cameras") {
        checkMember(element, "perspective", kPerspective, where);
        checkMember(element, "orthographic", kOrthographic, where);
      }
      if (key == "accessors" && element.contains("byteOffset") && !element.contains("bufferView"))
        throw Error(where + ".byteOffset needs a bufferView (glTF 3.6.2: zeros have no offset)");
      if (key == "accessors" && element.contains("sparse")) {
        checkObject(element["sparse"], kSparse, where + ".sparse");
        checkMember(element["sparse"], "indices", kSparseView, where + ".sparse");
        checkMember(element["sparse"], "values", kSparseView, where + ".sparse");
      }
      if (key == "nodes" && element.contains("extensions"))
        checkMember(element["extensions"], "KHR_lights_punctual", kNodeLight,
                    where + ".extensions");
    }
  }
  checkImageBufferViews(root);
  checkNodeMatrices(root);
  checkExtensions(root);
}

}  // namespace illum
