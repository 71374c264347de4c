#include "frame/FrameNeeds.hpp"

#include "scene/Scene.hpp"

#include <set>

namespace illum {

FrameNeeds FrameNeeds::all() {
  return {true, true, true, 15,   7,    true,  true,
          true, true, true, true, true, false, {"full layout: every channel and shader variant"}};
}

FrameNeeds FrameNeeds::of(const Scene& scene, std::optional<int> modelOverride) {
  FrameNeeds n{false, false, false, 0,     0,     false, false,
               false, false, false, false, false, true,  {}};
  const auto unit = [](const glm::vec3& c) {
    return glm::all(glm::greaterThanEqual(c, glm::vec3(0.0f))) &&
           glm::all(glm::lessThanEqual(c, glm::vec3(1.0f)));
  };
  // The materials the primitives draw with, the glTF default one (-1) included where it is used.
  std::set<int> used;
  bool occlusion = false;
  for (const auto& mesh : scene.meshes)
    for (const auto& p : mesh.primitives) {
      used.insert(p.material);
      const Material& m = scene.material(p.material);
      n.normalMaps = n.normalMaps || (m.normalTexture.used() && !p.tangents.empty());
      n.vertexColors = n.vertexColors || !p.colors.empty();
      n.texcoords1 = n.texcoords1 || !p.texcoords1.empty();
      for (const auto& s : m.textureSlots())
        n.textureTransforms =
            n.textureTransforms || (s.slot->used() && s.slot->uvTransform != glm::mat3(1.0f));
      n.transparent = n.transparent || m.alphaMode == AlphaMode::Blend;
      n.metallicRoughness = n.metallicRoughness || m.metallicRoughnessTexture.used();
      const bool occlusionUvs =
          m.occlusionTexture.texCoord == 1 ? !p.texcoords1.empty() : p.hasTexcoords;
      occlusion = occlusion || (m.occlusionTexture.used() && occlusionUvs);
    }
  bool metallicPbr = false;
  for (const int index : used) {
    const Material& m = scene.material(index);
    const int model = modelOverride ? *modelOverride : static_cast<int>(m.shadingModel());
    // pbr: F0 is at least 0.04; its ambient colour is rho, its diffuse rho (1 - metallic).
    const bool pbr = model == static_cast<int>(ShadingModel::Pbr);
    metallicPbr = metallicPbr || (pbr && !m.ka && m.metallic > 0.0f);
    n.specular = n.specular || pbr || !m.ks || glm::any(glm::greaterThan(*m.ks, glm::vec3(0.0f)));
    n.ambient = n.ambient || m.ka.has_value() || occlusion || metallicPbr;
    n.emissive = n.emissive || (glm::any(glm::greaterThan(m.emissive, glm::vec3(0.0f))));
    n.models |= 1u << model;
    for (const auto& c : {m.ka, m.kd, m.ks}) n.unitMaterials = n.unitMaterials && (!c || unit(*c));
    // metallic past 1 (a glTF factor the loader keeps) would make rho_s past 1 and rho_d negative
    n.unitMaterials =
        n.unitMaterials && unit(glm::vec3(m.baseColor)) && m.metallic >= 0.0f && m.metallic <= 1.0f;
  }
  for (const auto& light : scene.lights) n.lightTypes |= 1u << light.type();
  static const char* lightNames[] = {"directional", "point", "spot"};
  std::string models, lights;
  for (std::size_t i = 0; i < shadingModelNames().size(); ++i)
    if (n.models & (1u << i)) models += (models.empty() ? "" : ", ") + shadingModelNames()[i];
  for (int i = 0; i < 3; ++i)
    if (n.lightTypes & (1u << i)) lights += std::string(lights.empty() ? "" : ", ") + lightNames[i];
  n.reasons.push_back("shaders compiled for the models " + models + " and the lights " +
                      (lights.empty() ? "(none)" : lights));
  n.reasons.push_back(n.specular ? "specular: some material has a specular colour"
                                 : "no specular channel: every ks is 0");
  n.reasons.push_back(!n.ambient    ? "no ambient channel: rho_a = rho_d everywhere"
                      : occlusion   ? "ambient: some material has an occlusion texture"
                      : metallicPbr ? "ambient: some pbr material is metallic (rho_a = rho, its "
                                      "diffuse rho (1 - metallic))"
                                    : "ambient: some material sets ka");
  n.reasons.push_back(n.normalMaps
                          ? "normal maps: some primitive has one, with tangents"
                          : "no normal maps: no material has one (on a primitive with UVs)");
  n.reasons.push_back(n.vertexColors ? "vertex colours: some primitive has COLOR_0"
                                     : "no vertex colours: no primitive has COLOR_0");
  n.reasons.push_back(n.texcoords1 ? "TEXCOORD_1: some texture reads it"
                                   : "no TEXCOORD_1: no texture reads it");
  n.reasons.push_back(n.textureTransforms ? "texture transforms: some texture has one"
                                          : "no texture transforms");
  n.reasons.push_back(n.metallicRoughness ? "metallic-roughness textures: some material has one"
                                          : "no metallic-roughness textures");
  n.reasons.push_back(n.transparent ? "TransparentPass: some material is BLEND"
                                    : "no TransparentPass: no material is BLEND");
  n.reasons.push_back(n.emissive ? "emissive: some material emits"
                                 : "no emissive channel: nothing emits");
  n.reasons.push_back(n.unitMaterials
                          ? "material channels: square roots in 16-bit unorm (every rho in [0, 1])"
                          : "material channels: half floats (some material's colour passes 1)");
  return n;
}

}  // namespace illum
