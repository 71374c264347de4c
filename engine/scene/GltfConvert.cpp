#include "scene/GltfConvert.hpp"

#include "image/EncodedImage.hpp"
#include "scene/GltfExtras.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"

#include <tiny_gltf.h>
#include <algorithm>
#include <cmath>
#include <future>
#include <limits>
#include <map>
#include <numbers>
#include <thread>

namespace illum {

namespace {

glm::vec3 toVec3(const std::vector<double>& v, glm::vec3 fallback) {
  return v.size() >= 3 ? glm::vec3(v[0], v[1], v[2]) : fallback;
}

bool finiteNonNegative(double v) { return std::isfinite(v) && v >= 0.0; }

double number(const tinygltf::Value& object, const char* key, double fallback) {
  if (!object.Has(key)) return fallback;
  const auto& v = object.Get(key);
  return v.IsNumber() ? v.GetNumberAsDouble() : std::nan("");
}

// KHR_texture_transform: uv' = offset x rotation x scale x uv, with the rotation [cos sin; -sin
// cos] as rows (what three.js, Babylon.js and the TextureTransformTest sample agree on: glTF issue
// #1563); its texCoord replaces the textureInfo's.
glm::mat3 uvTransform(const tinygltf::Value& t, int& texCoord, const std::string& where) {
  double v[5] = {number(t, "rotation", 0.0), 0.0, 0.0, 1.0, 1.0};  // rotation, offset, scale
  for (int k = 0; k < 2; ++k) {
    const char* key = k == 0 ? "offset" : "scale";
    if (!t.Has(key)) continue;
    const auto& pair = t.Get(key);
    if (!pair.IsArray() || pair.ArrayLen() != 2)
      throw Error(where + ": KHR_texture_transform." + key + " must be [x, y]");
    for (int c = 0; c < 2; ++c)
      v[1 + 2 * k + c] = pair.Get(c).IsNumber() ? pair.Get(c).GetNumberAsDouble() : std::nan("");
  }
  for (const double x : v)
    if (!(std::abs(x) <= 1e6)) throw Error(where + ": KHR_texture_transform values must be finite");
  const double set = number(t, "texCoord", texCoord);
  if (!(set >= 0.0 && set <= 1e6 && set == std::floor(set)))
    throw Error(where + ": KHR_texture_transform.texCoord must be a whole number >= 0");
  texCoord = static_cast<int>(set);
  const float c = static_cast<float>(std::cos(v[0])), s = static_cast<float>(std::sin(v[0]));
  const glm::mat3 offset(1, 0, 0, 0, 1, 0, static_cast<float>(v[1]), static_cast<float>(v[2]), 1);
  const glm::mat3 rotation(c, -s, 0, s, c, 0, 0, 0, 1);
  const glm::mat3 scale(static_cast<float>(v[3]), 0, 0, 0, static_cast<float>(v[4]), 0, 0, 0, 1);
  return offset * rotation * scale;
}

// A textureInfo (any of glTF's three kinds) as the slot the material samples.
template <typename Info>
TextureSlot textureSlot(const tinygltf::Model& model, const Info& info, const std::string& where) {
  TextureSlot slot;
  if (info.index < 0) return slot;
  if (info.index >= static_cast<int>(model.textures.size()))
    throw Error(where + ": texture " + std::to_string(info.index) + " does not exist");
  slot.texCoord = info.texCoord;
  if (const auto t = info.extensions.find("KHR_texture_transform"); t != info.extensions.end())
    slot.uvTransform = uvTransform(t->second, slot.texCoord, where);
  if (slot.texCoord != 0 && slot.texCoord != 1) {
    log::warn(
        "{}: texture uses TEXCOORD_{}, only TEXCOORD_0 and TEXCOORD_1 are read; the texture "
        "is ignored",
        where, slot.texCoord);
    return {};
  }
  slot.texture = info.index;
  return slot;
}

}  // namespace

Material convertMaterial(const tinygltf::Model& model, int index) {
  const auto& src = model.materials[index];
  Material m;
  m.name = src.name.empty() ? "material " + std::to_string(index) : src.name;
  const std::string where = "material " + excerpt(m.name);
  const auto& pbr = src.pbrMetallicRoughness;
  if (pbr.baseColorFactor.size() == 4)
    m.baseColor = {pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2],
                   pbr.baseColorFactor[3]};
  m.metallic = static_cast<float>(pbr.metallicFactor);
  m.roughness = static_cast<float>(pbr.roughnessFactor);
  m.emissive = toVec3(src.emissiveFactor, glm::vec3(0.0f));
  for (float v : {m.baseColor.r, m.baseColor.g, m.baseColor.b, m.baseColor.a, m.metallic,
                  m.roughness, m.emissive.r, m.emissive.g, m.emissive.b})
    if (!finiteNonNegative(v))
      throw Error(where + ": colour and factor values must be finite and >= 0");
  m.baseColorTexture = textureSlot(model, pbr.baseColorTexture, where);
  m.metallicRoughnessTexture = textureSlot(model, pbr.metallicRoughnessTexture, where);
  m.emissiveTexture = textureSlot(model, src.emissiveTexture, where);
  m.normalTexture = textureSlot(model, src.normalTexture, where);
  m.occlusionTexture = textureSlot(model, src.occlusionTexture, where);
  m.normalScale = static_cast<float>(src.normalTexture.scale);
  m.occlusionStrength = static_cast<float>(src.occlusionTexture.strength);
  if (!std::isfinite(m.normalScale) || std::abs(m.normalScale) > 1e3f)
    throw Error(where + ": normalTexture.scale must be finite, in [-1000, 1000]");
  if (!(m.occlusionStrength >= 0.0f && m.occlusionStrength <= 1.0f))
    throw Error(where + ": occlusionTexture.strength must be in [0, 1]");
  for (const auto& [name, value] : src.extensions)
    if (name != "KHR_materials_emissive_strength") m.ignoredExtensions.push_back(name);
  if (const auto ext = src.extensions.find("KHR_materials_emissive_strength");
      ext != src.extensions.end() && ext->second.Has("emissiveStrength")) {
    const auto& v = ext->second.Get("emissiveStrength");
    const double strength = v.IsNumber() ? v.GetNumberAsDouble() : -1.0;
    if (!(strength >= 0.0 && strength <= 1e6))
      throw Error(where + ": KHR_materials_emissive_strength.emissiveStrength must be in [0, 1e6]");
    m.emissive *= static_cast<float>(strength);
    if (!(glm::max(m.emissive.r, glm::max(m.emissive.g, m.emissive.b)) <= 1e6f))
      throw Error(where + ": emissiveFactor x emissiveStrength must be at most 1e6");
  }
  m.alphaMode = src.alphaMode == "MASK"    ? AlphaMode::Mask
                : src.alphaMode == "BLEND" ? AlphaMode::Blend
                                           : AlphaMode::Opaque;
  m.alphaCutoff = static_cast<float>(src.alphaCutoff);
  m.doubleSided = src.doubleSided;

  const IllumExtras extras(src.extras, where);
  if (auto name = extras.string("model")) {
    m.model = parseShadingModel(*name);
    if (!m.model)
      throw Error(where + ": extras.illum.model must be phong, blinn-phong, toon or pbr, not '" +
                  *name + "'");
  }
  m.ka = extras.color("ka");
  m.kd = extras.color("kd");
  m.ks = extras.color("ks");
  // clamped when used
  if (auto s = extras.number("shininess")) m.shininess = static_cast<float>(*s);
  if (auto bands = extras.number("toonBands")) {
    if (*bands < 1 || *bands > 256 || *bands != std::floor(*bands))
      throw Error(where + ": extras.illum.toonBands must be an integer in [1, 256]");
    m.toonBands = static_cast<int>(*bands);
  }
  return m;
}

std::vector<TextureImage> convertTextures(const tinygltf::Model& model,
                                          const std::vector<Material>& materials, bool pixels) {
  // The images a material reads, through any of its textures.
  std::vector<bool> read(model.images.size());
  for (const Material& m : materials)
    for (const auto& slot : m.textureSlots())
      if (const int t = slot.slot->texture;
          t >= 0 && model.textures[t].source >= 0 &&
          model.textures[t].source < static_cast<int>(model.images.size()))
        read[model.textures[t].source] = true;
  std::vector<std::shared_ptr<const std::vector<std::uint8_t>>> decoded(model.images.size());
  if (pixels) {
    // Images that name one file are decoded once (the first), and share its pixels.
    std::vector<std::size_t> todo, same(model.images.size());
    std::map<std::string, std::size_t> firstNaming;
    for (std::size_t i = 0; i < read.size(); ++i) {
      same[i] = i;
      if (!read[i]) continue;
      const std::string& uri = model.images[i].uri;
      if (!uri.empty()) same[i] = firstNaming.try_emplace(uri, i).first->second;
      if (same[i] == i) todo.push_back(i);
    }
    const std::size_t batch = std::max(1u, std::thread::hardware_concurrency());
    for (std::size_t first = 0; first < todo.size(); first += batch) {
      std::vector<std::future<std::vector<std::uint8_t>>> running;
      for (std::size_t k = first; k < std::min(todo.size(), first + batch); ++k)
        running.push_back(std::async(std::launch::async, [&image = model.images[todo[k]]] {
          return decodeRgba8(image.image);
        }));
      for (std::size_t k = first; k < std::min(todo.size(), first + batch); ++k) {
        std::vector<std::uint8_t> rgba;
        try {
          rgba = running[k - first].get();
        } catch (const Error& e) {
          throw Error("image " + std::to_string(todo[k]) + ": " + e.what());
        }
        if (!rgba.empty())
          decoded[todo[k]] = std::make_shared<const std::vector<std::uint8_t>>(std::move(rgba));
      }
    }
    for (std::size_t i = 0; i < read.size(); ++i) decoded[i] = decoded[same[i]];
  }
  std::vector<TextureImage> out;
  for (std::size_t i = 0; i < model.textures.size(); ++i) {
    const auto& t = model.textures[i];
    TextureImage image;
    image.name = "texture " + std::to_string(i);
    const bool valid = t.source >= 0 && t.source < static_cast<int>(model.images.size());
    if (valid) {
      const auto& src = model.images[t.source];
      image.name = src.uri.empty() ? src.name : src.uri;
      image.rgba = decoded[t.source];  // textures may share an image: decoded and stored once
      image.width = src.width;
      image.height = src.height;
    }
    // A texture that silently went missing would render a plausible, wrong image.
    if ((!valid || (pixels && read[t.source])) && !image.rgba)
      throw Error("texture " + std::to_string(i) + " (" + excerpt(image.name) +
                  ") has no usable image (missing or undecodable)");
    if (t.sampler >= static_cast<int>(model.samplers.size()))
      throw Error("texture " + std::to_string(i) + " refers to sampler " +
                  std::to_string(t.sampler) + ", which does not exist");
    if (t.sampler >= 0) {
      const auto& s = model.samplers[t.sampler];
      const std::string where = "samplers[" + std::to_string(t.sampler) + "].";
      // Only glTF's enumerants reach the GL (another is a GL error, and an undefined texture).
      auto check = [&](const char* key, int value, std::initializer_list<int> allowed) {
        if (std::find(allowed.begin(), allowed.end(), value) == allowed.end())
          throw Error(where + key + ": " + std::to_string(value) + " is not a glTF sampler value");
      };
      check("magFilter", s.magFilter, {-1, 9728, 9729});  // -1: not given
      check("minFilter", s.minFilter, {-1, 9728, 9729, 9984, 9985, 9986, 9987});
      check("wrapS", s.wrapS, {33071, 33648, 10497});
      check("wrapT", s.wrapT, {33071, 33648, 10497});
      image.minFilter = s.minFilter > 0 ? s.minFilter : 0;
      image.magFilter = s.magFilter > 0 ? s.magFilter : 0;
      image.wrapS = s.wrapS, image.wrapT = s.wrapT;
    }
    out.push_back(std::move(image));
  }
  return out;
}

Camera convertCamera(const tinygltf::Camera& camera, const glm::mat4& world, int index) {
  const std::string where = "camera " + std::to_string(index);
  if (camera.type != "perspective" && camera.type != "orthographic")
    throw Error(where + ": type '" + camera.type +
                "' is not supported (perspective or orthographic)");
  const bool orthographic = camera.type == "orthographic";
  const auto& p = camera.perspective;
  const auto& o = camera.orthographic;
  if (!orthographic && !(p.yfov >= 1e-4 && p.yfov <= 3.14))
    throw Error(where + ": yfov must be in [1e-4, 3.14]");
  if (orthographic && !(o.ymag >= 1e-6 && o.ymag <= 1e6))
    throw Error(where + ": orthographic.ymag must be in [1e-6, 1e6]");
  // The scene file's bounds: a nearer plane leaves no depth precision; a farther one beyond float
  // range is the infinite projection it would become anyway (an orthographic one needs its far).
  const double znear = orthographic ? o.znear : p.znear, zfar = orthographic ? o.zfar : p.zfar;
  if (orthographic ? !(znear >= 0.0 && znear <= 1e6) : !(znear >= 1e-6 && znear <= 1e6))
    throw Error(where + ": znear must be in [" + (orthographic ? "0" : "1e-6") + ", 1e6]");
  if ((orthographic || zfar != 0.0) && !(zfar >= znear * 1.0001 + 1e-6))
    throw Error(where + ": zfar must be at least 1.0001 x znear");
  const bool finiteFar = zfar <= std::numeric_limits<float>::max();
  if (orthographic && !finiteFar)
    throw Error(where + ": an orthographic zfar must be finite in single precision");
  Camera c;
  // A scaled camera node (the Duck's camera sits under a 0.01 root) would otherwise scale every
  // light distance.
  if (!c.place(world))
    throw Error(
        where +
        ": its node's transform is singular (a zero scale), so the camera has no direction");
  if (orthographic)
    c.ymag = static_cast<float>(o.ymag);
  else
    c.yfov = static_cast<float>(p.yfov);
  c.znear = static_cast<float>(znear);
  if (zfar != 0.0 && finiteFar) c.zfar = static_cast<float>(zfar);
  return c;
}

std::optional<Light> nodeLight(const tinygltf::Model& model, const tinygltf::Node& node,
                               int nodeIndex, const glm::mat4& world) {
  const auto ext = node.extensions.find("KHR_lights_punctual");
  if (ext == node.extensions.end()) return std::nullopt;
  const std::string where = "node " + std::to_string(nodeIndex) + " light";
  if (!ext->second.Has("light") || !ext->second.Get("light").IsInt())
    throw Error(where + ": KHR_lights_punctual.light must be an index");
  const int index = ext->second.Get("light").Get<int>();
  if (index < 0 || index >= static_cast<int>(model.lights.size()))
    throw Error(where + " " + std::to_string(index) + " does not exist");
  const auto& src = model.lights[index];
  const std::string name = src.name.empty() ? "light " + std::to_string(index) : src.name;
  const std::string at = "light " + excerpt(name);
  // Shadows are asked for on the light, or on its node (docs/lighting.md, "Shadows").
  auto casts = IllumExtras(src.extras, at).boolean("castShadows");
  if (!casts) casts = IllumExtras(node.extras, where).boolean("castShadows");
  const auto made = [&](auto kind, const glm::mat4& at) {
    Light light{name, kind};
    light.castShadows = casts.value_or(false);
    light.place(at);
    return light;
  };

  LightColor color;
  color.color = toVec3(src.color, glm::vec3(1.0f));
  color.intensity = static_cast<float>(src.intensity);
  for (float v : {color.color.r, color.color.g, color.color.b, color.intensity})
    if (!finiteNonNegative(v)) throw Error(at + ": colour and intensity must be finite and >= 0");
  if (!(src.range >= 0.0) || !std::isfinite(src.range)) throw Error(at + ": range must be > 0");

  // Lights shine down the node's local -Z (Light::place); node scale changes neither range nor
  // intensity.
  auto local = [&](LocalLight& l) {
    static_cast<LightColor&>(l) = color;
    if (src.range > 0.0) l.range = static_cast<float>(src.range);
  };
  if (src.type == "point") {
    PointLight p;
    local(p);
    return made(p, world);
  }
  if (src.type == "spot") {
    SpotLight s;
    local(s);
    s.innerCone = static_cast<float>(src.spot.innerConeAngle);
    s.outerCone = static_cast<float>(src.spot.outerConeAngle);
    if (!(s.innerCone >= 0.0f && s.innerCone <= s.outerCone &&
          s.outerCone <= std::numbers::pi / 2 + 1e-6))
      throw Error(at + ": spot cone angles must satisfy 0 <= inner <= outer <= pi/2");
    auto exponent = IllumExtras(src.extras, at).number("spotExponent");
    if (!exponent) exponent = IllumExtras(node.extras, where).number("spotExponent");
    if (exponent && *exponent < 0) throw Error(at + ": spotExponent must be >= 0");
    s.exponent = static_cast<float>(exponent.value_or(0.0));
    return made(s, world);
  }
  if (src.type == "directional") {
    DirectionalLight d;
    static_cast<LightColor&>(d) = color;
    return made(d, world);
  }
  throw Error(at + ": type must be directional, point or spot (KHR_lights_punctual), not " +
              excerpt(src.type));
}

std::optional<glm::vec3> sceneAmbient(const tinygltf::Scene& scene) {
  return IllumExtras(scene.extras, "scene " + excerpt(scene.name)).color("ambient");
}

}  // namespace illum
