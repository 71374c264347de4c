#include "frame/GBufferLayout.hpp"

#include "frame/Resource.hpp"
#include "shared/bindings.h"
#include "util/EnumNames.hpp"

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

GBufferLayout GBufferLayout::make(NormalEncoding normal, PositionEncoding position,
                                  const FrameNeeds& needs) {
  GBufferLayout l;
  l.normal = normal;
  l.position = position;
  l.unitMaterials = needs.unitMaterials;
  const GLenum material = l.unitMaterials ? GL_RGBA16 : GL_RGBA16F;
  l.channels.push_back({"albedo", "GBUFFER_ALBEDO", material,
                        l.unitMaterials ? "sqrt(rho_d).rgb, (model + 4 x toon bands) / 65535"
                                        : "rho_d.rgb, model + 4 x toon bands"});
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
    l.channels.push_back({"specular", "GBUFFER_SPECULAR", material,
                          l.unitMaterials ? "sqrt(rho_s).rgb, log2(s) / 14 (pbr: sqrt(alpha))"
                                          : "rho_s.rgb, shininess (pbr: alpha)"});
  if (needs.ambient)
    l.channels.push_back({"ambient", "GBUFFER_AMBIENT", material,
                          l.unitMaterials ? "sqrt(rho_a).rgb" : "rho_a.rgb"});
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
  if (unitMaterials) out += "#define UNIT_MATERIALS\n";
  return out;
}

int GBufferLayout::bytesPerPixel() const {
  int bytes = 4;  // depth, 24 or 32 bits
  for (const auto& c : channels) bytes += bytesPerTexel(c.format);
  return bytes;
}

}  // namespace illum
