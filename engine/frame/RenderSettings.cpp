#include "frame/RenderSettings.hpp"

#include "util/EnumNames.hpp"

namespace illum {

namespace {

constexpr std::array<std::pair<const char*, RenderPath>, 4> kPaths{
    {{"deferred", RenderPath::Deferred},
     {"forward", RenderPath::Forward},
     {"gouraud", RenderPath::Gouraud},
     {"gouraud-flat", RenderPath::GouraudFlat}}};
constexpr std::array<std::pair<const char*, View>, 12> kViews{{{"final", View::Final},
                                                               {"albedo", View::Albedo},
                                                               {"normal", View::Normal},
                                                               {"depth", View::Depth},
                                                               {"position", View::Position},
                                                               {"material", View::Material},
                                                               {"ambient", View::Ambient},
                                                               {"diffuse", View::Diffuse},
                                                               {"specular", View::Specular},
                                                               {"shadows", View::Shadows},
                                                               {"shadow-maps", View::ShadowMaps},
                                                               {"light-count", View::LightCount}}};
constexpr std::array<std::pair<const char*, Lighting>, 5> kLightings{
    {{"auto", Lighting::Auto},
     {"volumes", Lighting::Volumes},
     {"fullscreen", Lighting::Fullscreen},
     {"tiled", Lighting::Tiled},
     {"clustered", Lighting::Clustered}}};
constexpr std::array<std::pair<const char*, ToneMap>, 4> kToneMaps{
    {{"clamp", ToneMap::Clamp},
     {"reinhard", ToneMap::Reinhard},
     {"aces", ToneMap::Aces},
     {"pbr-neutral", ToneMap::PbrNeutral}}};
constexpr std::array<std::pair<const char*, EdgeFilter>, 2> kEdgeFilters{
    {{"none", EdgeFilter::None}, {"fxaa", EdgeFilter::Fxaa}}};

}  // namespace

bool RenderSettings::gbufferView() const {
  return view == View::Albedo || view == View::Normal || view == View::Depth ||
         view == View::Position || view == View::Material || view == View::Shadows ||
         view == View::ShadowMaps || view == View::LightCount;
}

RenderPath parsePath(const std::string& s) { return parseEnum(kPaths, s, "--path"); }
View parseView(const std::string& s) { return parseEnum(kViews, s, "--view"); }
ToneMap parseToneMap(const std::string& s) { return parseEnum(kToneMaps, s, "--tonemap"); }
EdgeFilter parseEdgeFilter(const std::string& s) {
  return parseEnum(kEdgeFilters, s, "--edge-filter");
}
Lighting parseLighting(const std::string& s) { return parseEnum(kLightings, s, "--lighting"); }
const char* toString(Lighting l) { return nameOf(kLightings, l); }

namespace {
constexpr std::array<std::pair<const char*, GLenum>, 4> kHdrFormats{
    {{"auto", kHdrAuto},
     {"rgba16f", GL_RGBA16F},
     {"rgba32f", GL_RGBA32F},
     {"r11g11b10f", GL_R11F_G11F_B10F}}};
}  // namespace

GLenum parseHdrFormat(const std::string& s) { return parseEnum(kHdrFormats, s, "--hdr"); }
const char* hdrFormatName(GLenum format) { return nameOf(kHdrFormats, format); }
const char* toString(RenderPath p) { return nameOf(kPaths, p); }
const char* toString(View v) { return nameOf(kViews, v); }
const char* toString(ToneMap t) { return nameOf(kToneMaps, t); }
const char* toString(EdgeFilter f) { return nameOf(kEdgeFilters, f); }
std::vector<std::string> pathNames() { return namesOf(kPaths); }
std::vector<std::string> viewNames() { return namesOf(kViews); }
std::vector<std::string> toneMapNames() { return namesOf(kToneMaps); }
std::vector<std::string> edgeFilterNames() { return namesOf(kEdgeFilters); }
std::vector<std::string> lightingNames() { return namesOf(kLightings); }
std::vector<std::string> hdrFormatNames() { return namesOf(kHdrFormats); }

}  // namespace illum
