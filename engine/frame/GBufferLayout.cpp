#include "frame/GBufferLayout.hpp"

#include "frame/Resource.hpp"
#include "scene/Scene.hpp"
#include "shared/bindings.h"
#include "util/EnumNames.hpp"

#include <set>
#include <stdexcept>

namespace illum {

namespace {

constexpr std::array<std::pair<const char*, NormalEncoding>, 4> kNormals{
    {{"rgba8", NormalEncoding::Rgba8},
     {"oct16", NormalEncoding::Octahedral16},
     {"rgba16f", NormalEncoding::Rgba16f},
     {"rgba32f", NormalEncoding::Rgba32f}}};
constexpr std::array<std::pair<const char*, PositionEncoding>, 4> kPositions{
    {{"rgba16f", PositionEncoding::Rgba16f},
     {"rgba32f", PositionEncoding::Rgba32f},
     {"depth24", PositionEncoding::Depth24},
     {"depth32", PositionEncoding::Depth32}}};

}  // namespace

NormalEncoding parseNormalEncoding(const std::string& s) {
  return parseEnum(kNormals, s, "--normals");
}
PositionEncoding parsePositionEncoding(const std::string& s) {
  return parseEnum(kPositions, s, "--positions");
}
const char* toString(NormalEncoding e) { return nameOf(kNormals, e); }
const char* toString(PositionEncoding e) { return nameOf(kPositions, e); }
std::vector<std::string> normalEncodingNames() { return namesOf(kNormals); }
std::vector<std::string> positionEncodingNames() { return namesOf(kPositions); }

FrameNeeds FrameNeeds::all() {
  return {true,
          true,
          true,
          7,
          7,
          true,
          true,
          true,
          true,
          true,
          {"full layout: every channel and shader variant"}};
}

FrameNeeds FrameNeeds::of(const Scene& scene, std::optional<int> modelOverride) {
  FrameNeeds n{false, false, false, 0, 0, false, false, false, false, false, {}};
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
      for (const TextureSlot* t :
           {&m.baseColorTexture, &m.emissiveTexture, &m.normalTexture, &m.occlusionTexture})
        n.textureTransforms =
            n.textureTransforms || (t->used() && t->uvTransform != glm::mat3(1.0f));
      n.transparent = n.transparent || m.alphaMode == AlphaMode::Blend;
      const bool occlusionUvs =
          m.occlusionTexture.texCoord == 1 ? !p.texcoords1.empty() : p.hasTexcoords;
      occlusion = occlusion || (m.occlusionTexture.used() && occlusionUvs);
    }
  for (const int index : used) {
    const Material& m = scene.material(index);
    n.specular = n.specular || !m.ks || glm::any(glm::greaterThan(*m.ks, glm::vec3(0.0f)));
    n.ambient = n.ambient || m.ka.has_value() || occlusion;
    n.emissive = n.emissive || (glm::any(glm::greaterThan(m.emissive, glm::vec3(0.0f))));
    n.models |= 1u << (modelOverride ? *modelOverride : static_cast<int>(m.shadingModel()));
  }
  for (const auto& light : scene.lights) n.lightTypes |= 1u << light.type();
  static const char* modelNames[] = {"phong", "blinn-phong", "toon"};
  static const char* lightNames[] = {"directional", "point", "spot"};
  std::string models, lights;
  for (int i = 0; i < 3; ++i) {
    if (n.models & (1u << i)) models += std::string(models.empty() ? "" : ", ") + modelNames[i];
    if (n.lightTypes & (1u << i)) lights += std::string(lights.empty() ? "" : ", ") + lightNames[i];
  }
  n.reasons.push_back("shaders compiled for the models " + models + " and the lights " +
                      (lights.empty() ? "(none)" : lights));
  n.reasons.push_back(n.specular ? "specular: some material has a specular colour"
                                 : "no specular channel: every ks is 0");
  n.reasons.push_back(n.ambient ? (occlusion ? "ambient: some material has an occlusion texture"
                                             : "ambient: some material sets ka")
                                : "no ambient channel: rho_a = rho_d everywhere");
  n.reasons.push_back(n.normalMaps
                          ? "normal maps: some primitive has one, with tangents"
                          : "no normal maps: no material has one (on a primitive with UVs)");
  n.reasons.push_back(n.vertexColors ? "vertex colours: some primitive has COLOR_0"
                                     : "no vertex colours: no primitive has COLOR_0");
  n.reasons.push_back(n.texcoords1 ? "TEXCOORD_1: some texture reads it"
                                   : "no TEXCOORD_1: no texture reads it");
  n.reasons.push_back(n.textureTransforms ? "texture transforms: some texture has one"
                                          : "no texture transforms");
  n.reasons.push_back(n.transparent ? "TransparentPass: some material is BLEND"
                                    : "no TransparentPass: no material is BLEND");
  n.reasons.push_back(n.emissive ? "emissive: some material emits"
                                 : "no emissive channel: nothing emits");
  return n;
}

GBufferLayout GBufferLayout::make(NormalEncoding normal, PositionEncoding position,
                                  const FrameNeeds& needs) {
  GBufferLayout l;
  l.models = needs.models;
  l.lightTypes = needs.lightTypes;
  l.normalMaps = needs.normalMaps;
  l.vertexColors = needs.vertexColors;
  l.texcoords1 = needs.texcoords1;
  l.textureTransforms = needs.textureTransforms;
  l.normal = normal;
  l.position = position;
  l.channels.push_back(
      {"albedo", "GBUFFER_ALBEDO", GL_RGBA16F, "rho_d.rgb, model + 4 x toon bands"});
  switch (normal) {
    case NormalEncoding::Rgba8:
      l.channels.push_back({"normal", "GBUFFER_NORMAL", GL_RGBA8, "n.xyz x 0.5 + 0.5 (8-bit)"});
      break;
    case NormalEncoding::Octahedral16:
      l.channels.push_back({"normal", "GBUFFER_NORMAL", GL_RG16, "n, octahedral in 2 x 16 bits"});
      break;
    case NormalEncoding::Rgba16f:
      l.channels.push_back({"normal", "GBUFFER_NORMAL", GL_RGBA16F, "view-space n.xyz"});
      break;
    case NormalEncoding::Rgba32f:
      l.channels.push_back({"normal", "GBUFFER_NORMAL", GL_RGBA32F, "view-space n.xyz"});
      break;
  }
  if (needs.specular)
    l.channels.push_back({"specular", "GBUFFER_SPECULAR", GL_RGBA16F, "rho_s.rgb, shininess"});
  if (needs.ambient) l.channels.push_back({"ambient", "GBUFFER_AMBIENT", GL_RGBA16F, "rho_a.rgb"});
  if (needs.emissive)
    l.channels.push_back({"emissive", "GBUFFER_EMISSIVE", GL_RGBA16F, "emissive.rgb"});
  if (position == PositionEncoding::Rgba16f)
    l.channels.push_back({"position", "GBUFFER_POSITION", GL_RGBA16F, "view-space p.xyz"});
  if (position == PositionEncoding::Rgba32f)
    l.channels.push_back({"position", "GBUFFER_POSITION", GL_RGBA32F, "view-space p.xyz"});
  l.depthFormat =
      position == PositionEncoding::Depth24 ? GL_DEPTH_COMPONENT24 : GL_DEPTH_COMPONENT32F;
  static_assert(UNIT_GBUFFER_END <= UNIT_DEPTH, "the G-buffer's units run into the depth's");
  if (l.channels.size() > UNIT_GBUFFER_END - UNIT_GBUFFER)
    throw std::logic_error("the G-buffer layout has more channels than texture units");
  return l;
}

std::string GBufferLayout::defines() const {
  std::string out;
  for (std::size_t i = 0; i < channels.size(); ++i)
    out += "#define " + channels[i].define + " " + std::to_string(i) + "\n";
  out += std::string("#define NORMAL_") + toString(normal) + "\n";
  if (positionFromDepth()) out += "#define POSITION_FROM_DEPTH\n";
  // Variants: the branches of models and lights the scene does not have are compiled out.
  const char* models[] = {"HAS_PHONG", "HAS_BLINN_PHONG", "HAS_TOON"};
  const char* lights[] = {"HAS_DIRECTIONAL", "HAS_POINT", "HAS_SPOT"};
  for (int i = 0; i < 3; ++i) {
    if (this->models & (1u << i)) out += std::string("#define ") + models[i] + "\n";
    if (lightTypes & (1u << i)) out += std::string("#define ") + lights[i] + "\n";
  }
  if (normalMaps) out += "#define HAS_NORMAL_MAPS\n";
  if (vertexColors) out += "#define HAS_VERTEX_COLORS\n";
  if (texcoords1) out += "#define HAS_TEXCOORD_1\n";
  if (textureTransforms) out += "#define HAS_TEXTURE_TRANSFORMS\n";
  return out;
}

int GBufferLayout::bytesPerPixel() const {
  int bytes = 4;  // depth, 24 or 32 bits
  for (const auto& c : channels) bytes += bytesPerTexel(c.format);
  return bytes;
}

}  // namespace illum
