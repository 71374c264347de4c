#include "FrameOptions.hpp"

#include "Arguments.hpp"
#include "util/Errors.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <stdexcept>

namespace illum::cli {

namespace {

using Kind = FrameOption::Kind;

std::string number(float v) { return fmt::format("{}", v); }  // the shortest text that reads back
std::string onOff(bool on) { return on ? "on" : "off"; }

bool flagValue(const std::string& v, const char* option) {
  if (v != "on" && v != "off")
    throw UsageError(std::string(option) + " is on or off, not " + excerpt(v));
  return v == "on";
}

std::string choiceValue(const std::string& v, const char* option,
                        const std::vector<std::string>& choices) {
  for (const auto& c : choices)
    if (c == v) return c;
  std::string all;
  for (const auto& c : choices) all += (all.empty() ? "" : "|") + c;
  throw UsageError(std::string(option) + " must be " + all + ", not " + excerpt(v));
}

std::vector<std::string> modelNames() {
  std::vector<std::string> names{"material"};  // each material's own
  for (const auto& m : shadingModelNames()) names.push_back(m);
  return names;
}

std::vector<FrameOption> makeOptions() {
  return {
      {"--path", "path", Kind::Choice, pathNames(), 0, 0, 0, 0,
       [](const RenderSettings& s) { return std::string(toString(s.path)); },
       [](RenderSettings& s, const std::string& v) { s.path = parsePath(v); }},
      {"--model", "shading model", Kind::Choice, modelNames(), 0, 0, 0, 0,
       [](const RenderSettings& s) {
         return std::string(s.model ? toString(*s.model) : "material");
       },
       [](RenderSettings& s, const std::string& v) {
         s.model = parseShadingModel(v);
         if (!s.model && v != "material")
           throw UsageError("--model must be material|phong|blinn-phong|toon|pbr, not " +
                            excerpt(v));
       }},
      {"--lighting", "lighting", Kind::Choice, lightingNames(), 0, 0, 0, 0,
       [](const RenderSettings& s) { return std::string(toString(s.lighting)); },
       [](RenderSettings& s, const std::string& v) { s.lighting = parseLighting(v); }},
      {"--view", "view", Kind::Choice, viewNames(), 0, 0, 0, 0,
       [](const RenderSettings& s) { return std::string(toString(s.view)); },
       [](RenderSettings& s, const std::string& v) { s.view = parseView(v); }},
      {"--tonemap", "tone map", Kind::Choice, toneMapNames(), 0, 0, 0, 0,
       [](const RenderSettings& s) { return std::string(toString(s.tonemap)); },
       [](RenderSettings& s, const std::string& v) { s.tonemap = parseToneMap(v); }},
      {"--exposure",
       "exposure",
       Kind::Number,
       {},
       0.0,
       1e6,
       1.0 / 64,
       64.0,
       [](const RenderSettings& s) {
         return s.autoExposure ? std::string("auto") : number(s.exposure);
       },
       [](RenderSettings& s, const std::string& v) {
         s.autoExposure = v == "auto";
         if (!s.autoExposure) try {
             s.exposure = parseNumber(v, "--exposure", 0.0, 1e6);
           } catch (const UsageError&) {
             throw UsageError("--exposure expects `auto` or a number in [0, 1000000], got " +
                              excerpt(v));
           }
       },
       true,
       "auto"},
      {"--exposure-key",
       "auto exposure key",
       Kind::Number,
       {},
       1e-3,
       10.0,
       0.01,
       1.0,
       [](const RenderSettings& s) { return number(s.exposureKey); },
       [](RenderSettings& s, const std::string& v) {
         s.exposureKey = parseNumber(v, "--exposure-key", 1e-3, 10.0);
       }},
      {"--cutoff",
       "cutoff",
       Kind::Number,
       {},
       0.0,
       1.0,
       1e-4,
       0.1,
       [](const RenderSettings& s) { return number(s.cutoff); },
       [](RenderSettings& s, const std::string& v) {
         s.cutoff = parseNumber(v, "--cutoff", 0.0, 1.0);
       }},
      {"--hdr", "HDR format", Kind::Choice, hdrFormatNames(), 0, 0, 0, 0,
       [](const RenderSettings& s) { return std::string(hdrFormatName(s.hdrFormat)); },
       [](RenderSettings& s, const std::string& v) { s.hdrFormat = parseHdrFormat(v); }},
      {"--normals", "normals", Kind::Choice, normalEncodingNames(), 0, 0, 0, 0,
       [](const RenderSettings& s) { return std::string(toString(s.normals)); },
       [](RenderSettings& s, const std::string& v) { s.normals = parseNormalEncoding(v); }},
      {"--positions", "positions", Kind::Choice, positionEncodingNames(), 0, 0, 0, 0,
       [](const RenderSettings& s) { return std::string(toString(s.positions)); },
       [](RenderSettings& s, const std::string& v) { s.positions = parsePositionEncoding(v); }},
      {"--full-gbuffer",
       "full G-buffer",
       Kind::Flag,
       {},
       0,
       0,
       0,
       0,
       [](const RenderSettings& s) { return onOff(s.fullGBuffer); },
       [](RenderSettings& s, const std::string& v) {
         s.fullGBuffer = flagValue(v, "--full-gbuffer");
       }},
      // Shadows (docs/lighting.md, "Shadows"): on for the lights the scene makes cast.
      {"--shadows",
       "shadows",
       Kind::Choice,
       {"on", "off"},
       0,
       0,
       0,
       0,
       [](const RenderSettings& s) { return onOff(s.shadows.enabled); },
       [](RenderSettings& s, const std::string& v) {
         s.shadows.enabled = choiceValue(v, "--shadows", {"on", "off"}) == "on";
       }},
      {"--shadow-resolution",
       "shadow map size",
       Kind::Choice,
       {"256", "512", "1024", "2048", "4096", "8192"},
       0,
       0,
       0,
       0,
       [](const RenderSettings& s) { return std::to_string(s.shadows.resolution); },
       [](RenderSettings& s, const std::string& v) {
         s.shadows.resolution = std::stoi(
             choiceValue(v, "--shadow-resolution", {"256", "512", "1024", "2048", "4096", "8192"}));
       }},
      {"--shadow-pcf",
       "shadow filter (PCF)",
       Kind::Choice,
       {"1", "3", "5"},
       0,
       0,
       0,
       0,
       [](const RenderSettings& s) { return std::to_string(s.shadows.pcf); },
       [](RenderSettings& s, const std::string& v) {
         s.shadows.pcf = std::stoi(choiceValue(v, "--shadow-pcf", {"1", "3", "5"}));
       }},
      {"--shadow-cascades",
       "sun cascades",
       Kind::Choice,
       {"1", "2", "3", "4"},
       0,
       0,
       0,
       0,
       [](const RenderSettings& s) { return std::to_string(s.shadows.cascades); },
       [](RenderSettings& s, const std::string& v) {
         s.shadows.cascades = std::stoi(choiceValue(v, "--shadow-cascades", {"1", "2", "3", "4"}));
       }},
      {"--shadow-split",
       "cascade split",
       Kind::Number,
       {},
       0.0,
       1.0,
       0.01,
       1.0,
       [](const RenderSettings& s) { return number(s.shadows.split); },
       [](RenderSettings& s, const std::string& v) {
         s.shadows.split = parseNumber(v, "--shadow-split", 0.0, 1.0);
       }},
      {"--shadow-slope-bias",
       "shadow slope bias",
       Kind::Number,
       {},
       0.0,
       64.0,
       0.01,
       16.0,
       [](const RenderSettings& s) { return number(s.shadows.slopeBias); },
       [](RenderSettings& s, const std::string& v) {
         s.shadows.slopeBias = parseNumber(v, "--shadow-slope-bias", 0.0, 64.0);
       }},
      {"--shadow-constant-bias",
       "shadow constant bias",
       Kind::Number,
       {},
       0.0,
       1e4,
       0.01,
       100.0,
       [](const RenderSettings& s) { return number(s.shadows.constantBias); },
       [](RenderSettings& s, const std::string& v) {
         s.shadows.constantBias = parseNumber(v, "--shadow-constant-bias", 0.0, 1e4);
       }},
      {"--shadow-normal-offset",
       "shadow normal offset",
       Kind::Number,
       {},
       0.0,
       16.0,
       0.01,
       16.0,
       [](const RenderSettings& s) { return number(s.shadows.normalOffset); },
       [](RenderSettings& s, const std::string& v) {
         s.shadows.normalOffset = parseNumber(v, "--shadow-normal-offset", 0.0, 16.0);
       }},
      {"--supersample",
       "supersampling (K x K)",
       Kind::Choice,
       {"1", "2", "3", "4", "6", "8"},
       0,
       0,
       0,
       0,
       [](const RenderSettings& s) { return std::to_string(s.supersample); },
       [](RenderSettings& s, const std::string& v) {
         s.supersample = std::stoi(choiceValue(v, "--supersample", {"1", "2", "3", "4", "6", "8"}));
       }},
      {"--edge-filter", "edge filter", Kind::Choice, edgeFilterNames(), 0, 0, 0, 0,
       [](const RenderSettings& s) { return std::string(toString(s.edgeFilter)); },
       [](RenderSettings& s, const std::string& v) { s.edgeFilter = parseEdgeFilter(v); }},
      {"--anisotropy",
       "anisotropic filtering",
       Kind::Choice,
       {"1", "2", "4", "8", "16"},
       0,
       0,
       0,
       0,
       [](const RenderSettings& s) { return std::to_string(s.anisotropy); },
       [](RenderSettings& s, const std::string& v) {
         s.anisotropy = std::stoi(choiceValue(v, "--anisotropy", {"1", "2", "4", "8", "16"}));
       }},
      {"--no-toon-specular",
       "no toon specular",
       Kind::Flag,
       {},
       0,
       0,
       0,
       0,
       [](const RenderSettings& s) { return onOff(!s.toonSpecular); },
       [](RenderSettings& s, const std::string& v) {
         s.toonSpecular = !flagValue(v, "--no-toon-specular");
       }},
  };
}

}  // namespace

const std::vector<FrameOption>& frameOptions() {
  static const std::vector<FrameOption> rows = makeOptions();
  return rows;
}

const FrameOption& frameOption(std::string_view option) {
  for (const auto& row : frameOptions())
    if (row.option == option) return row;
  throw std::out_of_range("no frame option " + std::string(option));
}

bool allowed(const FrameOption& row, const std::string& choice, const RenderSettings& s) {
  if (row.option != std::string_view("--view")) return true;
  RenderSettings candidate = s;
  candidate.view = parseView(choice);
  return s.path == RenderPath::Deferred || !candidate.gbufferView();
}

void apply(const Change& change, RenderSettings& s) {
  const FrameOption& row = frameOption(change.option);
  if (change.value == "toggle" && row.kind == Kind::Flag) {
    row.set(s, row.get(s) == "on" ? "off" : "on");
  } else if ((change.value == "next" || change.value == "previous") && row.kind == Kind::Choice) {
    const auto& c = row.choices;
    const int n = static_cast<int>(c.size()), step = change.value == "next" ? 1 : n - 1;
    int i = static_cast<int>(std::find(c.begin(), c.end(), row.get(s)) - c.begin());
    for (int k = 0; k < n; ++k)
      if (i = (i + step) % n; allowed(row, c[i], s)) break;
    row.set(s, c[i]);
  } else {
    row.set(s, change.value);
  }
  if (s.path != RenderPath::Deferred && s.gbufferView()) s.view = View::Final;
}

}  // namespace illum::cli
