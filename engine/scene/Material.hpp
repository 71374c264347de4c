#pragma once
#include <array>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <string>
#include <vector>

namespace illum {

// The course's models, and glTF's metallic-roughness BRDF (docs/lighting.md, "The glTF model").
enum class ShadingModel {
  Phong = 0,
  BlinnPhong = 1,
  Toon = 2,
  Pbr = 3
};  // values match MODEL_* in light_data.h
enum class AlphaMode { Opaque, Mask, Blend };

const char* toString(ShadingModel);
// "phong" | "blinn-phong" | "toon" | "pbr"
std::optional<ShadingModel> parseShadingModel(const std::string& name);
// Every model's name, in MODEL_* order.
const std::vector<std::string>& shadingModelNames();

// A material's use of a texture (glTF textureInfo): which one, read through which UV set, after
// KHR_texture_transform (uv' = offset x rotation x scale x uv).
struct TextureSlot {
  int texture = -1;  // index into Scene::textures; -1: none
  int texCoord = 0;  // TEXCOORD_0 or TEXCOORD_1
  glm::mat3 uvTransform{1.0f};
  bool used() const { return texture >= 0; }
};

// A glTF material with the `extras.illum` overrides, mapped as docs/lighting.md says.
struct Material {
  std::string name;
  glm::vec4 baseColor{1.0f};
  TextureSlot baseColorTexture;  // sRGB
  glm::vec3 emissive{0.0f};      // emissiveFactor x KHR_materials_emissive_strength
  TextureSlot emissiveTexture;   // sRGB
  TextureSlot normalTexture;     // linear, tangent space
  float normalScale = 1.0f;
  TextureSlot occlusionTexture;  // linear, red channel
  float occlusionStrength = 1.0f;
  float metallic = 1.0f;
  float roughness = 1.0f;
  TextureSlot metallicRoughnessTexture;  // linear: blue x metallic, green x roughness
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f;
  bool doubleSided = false;
  std::vector<std::string> ignoredExtensions;  // the file's material extensions illum does not read

  // extras.illum
  std::optional<ShadingModel> model;
  std::optional<glm::vec3> ka, kd, ks;
  std::optional<float> shininess;
  int toonBands = 4;

  // Every texture slot in SLOT_* order (bindings.h), with its name for messages and whether it
  // holds colour (sRGB) or data.
  template <class Texture>
  struct Slot {
    const char* name;
    Texture* slot;
    bool srgb;
  };
  std::array<Slot<TextureSlot>, 5> textureSlots() { return slotsOf<TextureSlot>(*this); }
  std::array<Slot<const TextureSlot>, 5> textureSlots() const {
    return slotsOf<const TextureSlot>(*this);
  }

  // Derived as docs/lighting.md says; the shaders apply the same rule per pixel once textures are
  // sampled.
  glm::vec3 diffuseFactor() const { return kd ? *kd : glm::vec3(baseColor); }
  float specularExponent() const;  // given or from roughness, clamped to [1, 10000]
  // A material that names no model is glTF content, drawn with glTF's BRDF as its author saw it.
  ShadingModel shadingModel() const { return model.value_or(ShadingModel::Pbr); }

private:
  template <class Texture, class Self>
  static std::array<Slot<Texture>, 5> slotsOf(Self& m) {
    return {{{"base colour", &m.baseColorTexture, true},
             {"emissive", &m.emissiveTexture, true},
             {"normal", &m.normalTexture, false},
             {"occlusion", &m.occlusionTexture, false},
             {"metallic-roughness", &m.metallicRoughnessTexture, false}}};
  }
};

// s = clamp(2/alpha^2 - 2, 1, 10000) with alpha = clamp(roughness, 0.03, 1)^2.
float shininessFromRoughness(float roughness);
float clampShininess(float s);

}  // namespace illum
