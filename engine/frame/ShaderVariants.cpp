#include "frame/ShaderVariants.hpp"

#include "shared/light_data.h"

#include <algorithm>

namespace illum {

const std::vector<ShaderVariants::Variant>& ShaderVariants::registry() {
  static const std::vector<Variant> variants{
      {"HAS_PHONG", [](const FrameNeeds& n) { return (n.models & (1u << MODEL_PHONG)) != 0; }},
      {"HAS_BLINN_PHONG",
       [](const FrameNeeds& n) { return (n.models & (1u << MODEL_BLINN_PHONG)) != 0; }},
      {"HAS_TOON", [](const FrameNeeds& n) { return (n.models & (1u << MODEL_TOON)) != 0; }},
      {"HAS_PBR", [](const FrameNeeds& n) { return (n.models & (1u << MODEL_PBR)) != 0; }},
      {"HAS_DIRECTIONAL",
       [](const FrameNeeds& n) { return (n.lightTypes & (1u << LIGHT_DIRECTIONAL)) != 0; }},
      {"HAS_POINT", [](const FrameNeeds& n) { return (n.lightTypes & (1u << LIGHT_POINT)) != 0; }},
      {"HAS_SPOT", [](const FrameNeeds& n) { return (n.lightTypes & (1u << LIGHT_SPOT)) != 0; }},
      {"HAS_NORMAL_MAPS", [](const FrameNeeds& n) { return n.normalMaps; }},
      {"HAS_VERTEX_COLORS", [](const FrameNeeds& n) { return n.vertexColors; }},
      {"HAS_TEXCOORD_1", [](const FrameNeeds& n) { return n.texcoords1; }},
      {"HAS_TEXTURE_TRANSFORMS", [](const FrameNeeds& n) { return n.textureTransforms; }},
      {"HAS_METALLIC_ROUGHNESS", [](const FrameNeeds& n) { return n.metallicRoughness; }},
      {"HAS_SHADOWS", [](const FrameNeeds& n) { return n.shadows; }},
  };
  return variants;
}

ShaderVariants ShaderVariants::of(const FrameNeeds& needs) {
  ShaderVariants v;
  for (const Variant& r : registry())
    if (r.on(needs)) v.defines.emplace_back(r.define);
  return v;
}

bool ShaderVariants::has(const std::string& define) const {
  return std::find(defines.begin(), defines.end(), define) != defines.end();
}

std::string ShaderVariants::source() const {
  std::string out;
  for (const auto& d : defines) out += "#define " + d + "\n";
  return out;
}

}  // namespace illum
