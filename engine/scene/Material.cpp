#include "scene/Material.hpp"

#include <algorithm>
#include <cmath>

namespace illum {

const char* toString(ShadingModel m) {
  switch (m) {
    case ShadingModel::Phong: return "phong";
    case ShadingModel::BlinnPhong: return "blinn-phong";
    case ShadingModel::Toon: return "toon";
    case ShadingModel::Pbr: return "pbr";
  }
  return "?";
}

std::optional<ShadingModel> parseShadingModel(const std::string& name) {
  if (name == "phong") return ShadingModel::Phong;
  if (name == "blinn-phong") return ShadingModel::BlinnPhong;
  if (name == "toon") return ShadingModel::Toon;
  if (name == "pbr") return ShadingModel::Pbr;
  return std::nullopt;
}

const std::vector<std::string>& shadingModelNames() {
  static const std::vector<std::string> names{"phong", "blinn-phong", "toon", "pbr"};
  return names;
}

float clampShininess(float s) { return std::isnan(s) ? 1.0f : std::clamp(s, 1.0f, 10000.0f); }

float shininessFromRoughness(float roughness) {
  const float r = std::clamp(std::isnan(roughness) ? 1.0f : roughness, 0.03f, 1.0f);
  const float alpha = r * r;
  return clampShininess(2.0f / (alpha * alpha) - 2.0f);
}

float Material::specularExponent() const {
  return shininess ? clampShininess(*shininess) : shininessFromRoughness(roughness);
}

}  // namespace illum
