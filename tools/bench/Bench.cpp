#include "Bench.hpp"

#include "FrameTimes.hpp"
#include "Machine.hpp"
#include "PairFloor.hpp"
#include "ShadowError.hpp"

#include "image/ImageMetrics.hpp"
#include "render/Renderer.hpp"
#include "scene/SceneFile.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <functional>

namespace illum::bench {

namespace {

struct Technique {
  const char* name;
  RenderPath path;
  Lighting lighting;
  bool reference = false;  // 32-bit float HDR and every light unbounded, whatever --cutoffs says
};
constexpr Technique kTechniques[] = {
    {"forward", RenderPath::Forward, Lighting::Volumes},
    {"deferred-fullscreen", RenderPath::Deferred, Lighting::Fullscreen},
    {"deferred-volumes", RenderPath::Deferred, Lighting::Volumes},
    {"deferred-tiled", RenderPath::Deferred, Lighting::Tiled},
    {"deferred-clustered", RenderPath::Deferred, Lighting::Clustered},
    {"default", RenderPath::Deferred, Lighting::Auto},  // what `illum render` does
    {"gouraud", RenderPath::Gouraud, Lighting::Volumes},
    {"reference", RenderPath::Forward, Lighting::Volumes, true}};

constexpr float kUnbounded = 1e-9f;  // a cutoff so small that every light's range covers the scene

const Technique& technique(const std::string& name) {
  for (const auto& t : kTechniques)
    if (name == t.name) return t;
  throw UsageError("unknown technique '" + name + "'");
}

// The scene with N lights. A scene file's light generators are scaled to make them (its lights keep
// their ranges and colours); otherwise N coloured point lights are scattered over the scene, each
// reaching a fifth of it at the default cutoff (no explicit range, so the cutoff decides their
// reach).
Scene withLights(const Scene& base, int count) {
  Scene scene = base;
  const std::size_t generated = base.lights.size() - base.fixedLights;
  if (!base.generators.empty() && generated > 0) {
    regenerateLights(scene,
                     static_cast<float>(std::max(0, count - static_cast<int>(base.fixedLights))) /
                         static_cast<float>(generated));
    return scene;
  }
  scene.lights.clear();
  scene.animation = {};
  const Bounds b = base.bounds();
  const float reach = (b.valid() ? b.radius() : 1.0f) * 0.2f;
  LightGenerator g;
  g.count = count;
  g.seed = 1234;
  g.min = b.valid() ? b.min : glm::vec3(-1.0f);
  g.max = b.valid() ? glm::mix(b.min, b.max, glm::vec3(1.0f, 0.5f, 1.0f)) : glm::vec3(1.0f);
  g.intensity = reach * reach / 256.0f;
  g.colorSpread = 0.7f;
  generateLights(scene, g);
  return scene;
}

nlohmann::json errorJson(const ErrorStats& e) {
  return {{"psnr_db", std::isfinite(e.psnr) ? nlohmann::json(e.psnr) : nlohmann::json("inf")},
          {"max", e.maxAbs},
          {"mean", e.meanAbs}};
}

nlohmann::json shadowJson(const ShadowSettings& s) {
  if (!s.enabled) return "off";
  return {{"resolution", s.resolution},     {"pcf", s.pcf},
          {"cascades", s.cascades},         {"split", s.split},
          {"slope_bias", s.slopeBias},      {"constant_bias", s.constantBias},
          {"normal_offset", s.normalOffset}};
}

// What a shadow setting costs and how wrong it is: the ShadowPass's time, the lighting passes'
// (those that read the lights), the maps' bytes, and the error against exact visibility.
void addShadows(nlohmann::json& entry, const Renderer& r, const ShadowSettings& s,
                const ShadowTruth* truth, const HdrImage& hdr) {
  entry["shadows"] = shadowJson(s);
  double shadowMs = 0.0, lightingMs = 0.0;
  for (std::size_t i = 0; i < r.passTimes().size(); ++i) {
    const std::string pass = r.passTimes()[i].pass;
    if (pass == "ShadowPass")
      shadowMs += r.passTimes()[i].ms;
    else if (r.plan().steps()[i].io.uses(resource::kLights))
      lightingMs += r.passTimes()[i].ms;
  }
  entry["shadow_pass_ms"] = shadowMs;
  entry["lighting_ms"] = lightingMs;
  const auto* maps = r.plan().find(resource::kShadowMaps);
  entry["shadow_bytes"] = maps ? maps->desc.size(r.settings().width, r.settings().height) : 0;
  if (!truth) return;
  const ShadowError e = shadowError(*truth, hdr);
  entry["shadow_error"] = {
      {"v_wrong_fraction", e.wrongFraction},
      {"psnr_db", std::isfinite(e.psnr) ? nlohmann::json(e.psnr) : nlohmann::json("inf")}};
}

// One configuration a bench times: a technique with the knobs of one point of the sweep.
struct Configuration {
  std::string technique;
  RenderSettings settings;
  std::string varied;  // the knobs the sweep varies, so that each progress line says which run
};

// One knob a sweep turns: each value sets the settings, and has the words a progress line gives it.
struct Knob {
  enum class Scope {
    Every,     // every technique runs every value
    GBuffer,   // the forward paths run only the first: the knob means nothing to them
    Sampling,  // the reference runs only the first: it is one exact sample a pixel
  };
  Scope scope;
  std::vector<std::function<void(RenderSettings&)>> values;
  std::vector<std::string> labels;  // " hdr rgba32f"; empty where the sweep does not vary it
};

template <class T, class Set, class Label>
Knob knob(Knob::Scope scope, const std::vector<T>& values, Set set, Label label,
          bool named = false) {
  Knob k{scope, {}, {}};
  for (const T& v : values) {
    k.values.push_back([set, v](RenderSettings& s) { set(s, v); });
    const std::string words = label(v);
    k.labels.push_back((named || values.size() > 1) && !words.empty() ? " " + words : "");
  }
  return k;
}

// What a sweep turns, in the order its configurations nest (the last turns fastest).
std::vector<Knob> knobsOf(const Options& o) {
  using S = Knob::Scope;
  using R = RenderSettings;
  const std::vector<ShadowSettings> shadows =
      o.shadows.empty() ? std::vector<ShadowSettings>{ShadowSettings{}} : o.shadows;
  return {
      knob(
          S::Every, shadows, [](R& s, const ShadowSettings& v) { s.shadows = v; },
          [](const ShadowSettings& v) { return "shadows " + shadowKnobs(shadowJson(v)); },
          !o.shadows.empty()),
      knob(
          S::Every, o.cutoffs, [](R& s, float v) { s.cutoff = v; },
          [](float) { return std::string(); }),  // each progress line names its cutoff
      knob(
          S::Every, o.hdrFormats, [](R& s, GLenum v) { s.hdrFormat = v; },
          [](GLenum v) { return fmt::format("hdr {}", hdrFormatName(v)); }),
      knob(
          S::GBuffer, o.normals, [](R& s, NormalEncoding v) { s.normals = v; },
          [](NormalEncoding v) { return fmt::format("normals {}", toString(v)); }),
      knob(
          S::GBuffer, o.positions, [](R& s, PositionEncoding v) { s.positions = v; },
          [](PositionEncoding v) { return fmt::format("positions {}", toString(v)); }),
      knob(
          S::GBuffer, o.fullLayouts, [](R& s, bool v) { s.fullGBuffer = v; },
          [](bool v) { return fmt::format("layout {}", v ? "full" : "derived"); }),
      knob(
          S::Every, o.gpuSrgbDecodes, [](R& s, bool v) { s.gpuSrgbDecode = v; },
          [](bool v) { return fmt::format("srgb-decode {}", v ? "gpu" : "exact"); }),
      knob(
          S::Sampling, o.supersamples, [](R& s, int v) { s.supersample = v; },
          [](int v) { return fmt::format("supersample {}", v); }),
      knob(
          S::Sampling, o.edgeFilters, [](R& s, EdgeFilter v) { s.edgeFilter = v; },
          [](EdgeFilter v) { return fmt::format("edge-filter {}", toString(v)); }),
      knob(
          S::Sampling, o.anisotropies, [](R& s, int v) { s.anisotropy = v; },
          [](int v) { return fmt::format("anisotropy {}", v); }),
  };
}

// Every technique at every point of the knobs' cross product that it measures.
std::vector<Configuration> configurations(const Options& o, int width, int height) {
  const std::vector<Knob> knobs = knobsOf(o);
  std::vector<Configuration> configs;
  for (const auto& name : o.techniques) {
    const Technique& t = technique(name);
    std::vector<std::size_t> at(knobs.size(), 0);  // the point: each knob's value
    for (bool more = true; more;) {
      RenderSettings s;
      s.width = width, s.height = height, s.path = t.path, s.lighting = t.lighting;
      std::string varied;
      bool measured = true;
      for (std::size_t k = 0; k < knobs.size(); ++k) {
        const bool applies =
            knobs[k].scope == Knob::Scope::Every ||
            (knobs[k].scope == Knob::Scope::GBuffer ? t.path == RenderPath::Deferred
                                                    : !t.reference);
        measured = measured && (applies || at[k] == 0);
        knobs[k].values[at[k]](s);
        if (applies) varied += knobs[k].labels[at[k]];
      }
      if (t.reference) {
        s.cutoff = kUnbounded, s.hdrFormat = GL_RGBA32F;
        s.supersample = 1, s.edgeFilter = EdgeFilter::None;
      }
      if (measured) configs.push_back({name, s, varied});
      // the next point, the last knob turning fastest
      more = false;
      for (std::size_t k = knobs.size(); k-- > 0 && !more;)
        if (++at[k] < knobs[k].values.size())
          more = true;
        else
          at[k] = 0;
    }
  }
  return configs;
}

// LIGHTING.md's reference for anti-aliasing is large K: where a sweep anti-aliases, each
// configuration's error is measured against K = 8 (or the sweep's largest, if larger).
int referenceSupersample(const Options& o) {
  const int largest = *std::max_element(o.supersamples.begin(), o.supersamples.end());
  const bool antiAliases =
      largest > 1 || std::any_of(o.edgeFilters.begin(), o.edgeFilters.end(),
                                 [](EdgeFilter f) { return f != EdgeFilter::None; });
  return antiAliases ? std::max(8, largest) : 1;
}

// What a bench compares each configuration's frame with.
struct Truth {
  HdrImage hdr;
  LdrImage ldr;
  std::optional<ShadowTruth> shadows;  // exact visibility, when the bench sweeps shadow settings
};

// A configuration's entry but for its frame times: its passes' times (of the frame `r` renders
// now), its sizes, its pixel-light pairs and its errors against the truth.
nlohmann::json measure(const Scene& scene, const Configuration& c, Renderer& r,
                       const Truth& truth) {
  const RenderSettings& s = c.settings;
  const bool deferred = s.path == RenderPath::Deferred;
  r.render();
  nlohmann::json passes = nlohmann::json::object();
  for (const auto& p : r.passTimes()) passes[p.pass] = p.ms;
  const HdrImage hdr = r.readHdr();
  const LdrImage ldr = r.readLdr();
  nlohmann::json pairs = nullptr, lit = nullptr;
  if (const auto counted = countPairs(scene, s, r.lighting()))
    pairs = counted->shaded, lit = counted->reached;
  const double peak =
      std::max(1e-6f, *std::max_element(truth.hdr.rgb.begin(), truth.hdr.rgb.end()));
  nlohmann::json entry = {{"technique", c.technique},
                          {"width", s.width},
                          {"height", s.height},
                          {"lights", static_cast<int>(scene.lights.size())},
                          {"cutoff", s.cutoff},
                          {"hdr", hdrFormatName(r.resolvedSettings().hdrFormat)},
                          {"normals", deferred ? toString(s.normals) : "-"},
                          {"positions", deferred ? toString(s.positions) : "-"},
                          {"layout", deferred ? (s.fullGBuffer ? "full" : "derived") : "-"},
                          {"srgb_decode", s.gpuSrgbDecode ? "gpu" : "exact"},
                          {"supersample", s.supersample},
                          {"edge_filter", toString(s.edgeFilter)},
                          {"anisotropy", s.anisotropy},
                          {"lighting", deferred ? toString(r.lighting()) : "-"},
                          {"passes_ms", passes},
                          {"gbuffer_bytes_per_pixel", deferred ? r.layout().bytesPerPixel() : 0},
                          {"target_bytes", r.resources().bytes()},
                          {"pixel_light_pairs", pairs},
                          {"pixel_light_pairs_lit", lit},
                          {"error",
                           {{"hdr", errorJson(compareImages(hdr, truth.hdr, peak))},
                            {"ldr", errorJson(compareImages(ldr, truth.ldr))},
                            {"ldr_fraction_over_1", fractionOver(ldr, truth.ldr, 1)}}}};
  if (!pairs.is_null() && pairs.get<double>() > 0) {
    entry["empty_pair_fraction"] = 1.0 - lit.get<double>() / pairs.get<double>();
    // The passes that shade the pairs (those that read the lights) alone, without the fixed cost
    // of the G-buffer and tone map; passTimes() follows the plan's steps.
    double shading = 0.0;
    for (std::size_t i = 0; i < r.passTimes().size(); ++i)
      if (r.plan().steps()[i].io.uses(resource::kLights)) shading += r.passTimes()[i].ms;
    entry["lighting_ns_per_pair"] = shading * 1e6 / pairs.get<double>();
  }
  addShadows(entry, r, s.shadows, truth.shadows ? &*truth.shadows : nullptr, hdr);
  return entry;
}

}  // namespace

const std::vector<std::string>& techniqueNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& t : kTechniques) n.push_back(t.name);
    return n;
  }();
  return names;
}

Renderer::PassClock passClockFor(std::string_view renderer) {
  const bool software = renderer.find("llvmpipe") != std::string_view::npos ||
                        renderer.find("softpipe") != std::string_view::npos;
  return software ? Renderer::PassClock::Finish : Renderer::PassClock::TimerQuery;
}

std::optional<PixelLightPairs> countPairs(const Scene& scene, const RenderSettings& s,
                                          Lighting lighting) {
  if (s.path == RenderPath::Gouraud || s.path == RenderPath::GouraudFlat) return std::nullopt;
  RenderSettings counting = s;
  counting.path = RenderPath::Deferred;
  counting.lighting = s.path == RenderPath::Forward ? Lighting::Fullscreen : lighting;
  counting.view = View::LightCount;
  counting.hdrFormat = GL_RGBA32F;
  counting.thumbnails = false;
  // a supersampled frame shades every sub-pixel: its pairs are those of the frame it runs
  counting.width *= s.supersample;
  counting.height *= s.supersample;
  counting.supersample = 1;
  Renderer counter(scene, counting);
  counter.render();
  const HdrImage c = counter.readHdr();
  PixelLightPairs pairs;
  for (std::size_t i = 0; i < c.rgb.size(); i += 3)
    pairs.shaded += c.rgb[i], pairs.reached += c.rgb[i + 1];
  return pairs;
}

nlohmann::json run(const Scene& base, const Options& o, const std::string& renderer) {
  const Machine machine = Machine::current();
  log::info("on {}", machine.describe());
  nlohmann::json results = nlohmann::json::array();
  const bool timerQueries =
      o.clock == "timer" ||
      (o.clock == "auto" && passClockFor(renderer) == Renderer::PassClock::TimerQuery);
  const std::vector<int> counts = o.lights.empty() ? std::vector<int>{-1} : o.lights;
  const int rounds = std::min(o.rounds, o.frames);
  for (const auto& [width, height] : o.sizes)
    for (const int count : counts) {
      const Scene scene = count < 0 ? base : withLights(base, count);
      // The reference: per-pixel forward, 32-bit float, every light unbounded (a vanishing cutoff).
      RenderSettings reference;
      reference.width = width, reference.height = height;
      reference.path = RenderPath::Forward;
      reference.hdrFormat = GL_RGBA32F;
      reference.cutoff = kUnbounded;
      // Anti-aliased too where the sweep anti-aliases, and filtered as sharply as it filters.
      RenderSettings sampledReference = reference;
      sampledReference.supersample = referenceSupersample(o);
      sampledReference.anisotropy = *std::max_element(o.anisotropies.begin(), o.anisotropies.end());
      Renderer refRenderer(scene, sampledReference);
      refRenderer.render();
      const Truth truth{
          refRenderer.readHdr(), refRenderer.readLdr(),
          o.shadows.empty() ? std::nullopt : std::optional(shadowTruth(scene, reference))};
      const std::vector<Configuration> configs = configurations(o, width, height);
      const double floor = pairFloorNs(width, height);
      log::info("{}x{}: the floor, one Blinn-Phong pair with the light in registers: {:.2f} ns",
                width, height, floor);
      std::vector<FrameTimes> times(configs.size(), FrameTimes(rounds));
      std::vector<nlohmann::json> entries(configs.size());
      // Round after round, every configuration in turn, each round starting one further on: a
      // machine busy for a while slows them all, not the few that ran then.
      for (int round = 0; round < rounds; ++round)
        for (std::size_t k = 0; k < configs.size(); ++k) {
          const std::size_t i = (k + static_cast<std::size_t>(round)) % configs.size();
          const Configuration& c = configs[i];
          Renderer r(scene, c.settings);
          for (int f = 0; f < o.warmup; ++f) r.render(), glFinish();
          std::vector<double> ms;
          for (int f = 0; f < framesInRound(o.frames, rounds, round); ++f) {
            const auto start = std::chrono::steady_clock::now();
            r.render();
            glFinish();
            ms.push_back(
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count());
            times[i].add(round, ms.back());
          }
          std::sort(ms.begin(), ms.end());
          log::info("round {}/{}: {} {}x{} {} lights cutoff {}{}: {:.1f} ms", round + 1, rounds,
                    c.technique, width, height, scene.lights.size(), c.settings.cutoff, c.varied,
                    ms[ms.size() / 2]);
          if (round == 0) {
            r.setPassTiming(timerQueries ? Renderer::PassClock::TimerQuery
                                         : Renderer::PassClock::Finish);
            entries[i] = measure(scene, c, r, truth);
          }
        }
      for (std::size_t i = 0; i < configs.size(); ++i) {
        nlohmann::json& entry = entries[i];
        entry["frame_ms"] = times[i].json();
        entry["floor_ns_per_pair"] = floor;
        if (entry.contains("lighting_ns_per_pair"))
          entry["lighting_over_floor"] = entry["lighting_ns_per_pair"].get<double>() / floor;
        if (entry.contains("pixel_light_pairs") && !entry["pixel_light_pairs"].is_null() &&
            entry["pixel_light_pairs"].get<double>() > 0)
          entry["ns_per_pair"] =
              times[i].percentile(0.5) * 1e6 / entry["pixel_light_pairs"].get<double>();
        if (times[i].spread() > kLargeSpread)
          log::warn(
              "{} {}x{}{}: its {} rounds' medians spread {:.0f}% of the median: the machine was "
              "busy; differences smaller than that are noise (--rounds, --frames)",
              configs[i].technique, width, height, configs[i].varied, rounds,
              100.0 * times[i].spread());
        results.push_back(std::move(entry));
      }
    }
  return {{"schema", "illum-bench/1"},
          {"scene", base.source},
          {"renderer", renderer},
          {"machine", machine.json()},
          {"machine_summary", machine.describe()},
          {"clock", timerQueries
                        ? "frames: glFinish + steady_clock; passes: GL_TIME_ELAPSED timer queries"
                        : "glFinish + steady_clock (timer queries under-read on llvmpipe)"},
          {"frames", o.frames},
          {"warmup", o.warmup},
          {"rounds", rounds},
          {"reference",
           {{"path", "forward"},
            {"hdr", "RGBA32F"},
            {"position", "RGBA32F"},
            {"cutoff", kUnbounded},
            {"supersample", referenceSupersample(o)},
            {"anisotropy", *std::max_element(o.anisotropies.begin(), o.anisotropies.end())}}},
          {"results", results}};
}

}  // namespace illum::bench
