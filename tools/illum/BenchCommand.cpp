#include "Arguments.hpp"
#include "Commands.hpp"
#include "FrameOptions.hpp"
#include "RenderOptions.hpp"
#include "Usage.hpp"
#include "bench/Bench.hpp"
#include "context/Context.hpp"
#include "frame/RenderSettings.hpp"
#include "scene/SceneLimits.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"
#include "util/OutputFiles.hpp"
#include "util/Paths.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

namespace illum::cli {

namespace {

// "a,b,c" -> {a, b, c}; an empty item ("2," or "2,,3") stays, and is refused by its parser.
std::vector<std::string> list(const std::string& text) {
  std::vector<std::string> out;
  for (std::size_t start = 0;;) {
    const auto comma = text.find(',', start);
    out.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

template <class T, class F>
std::vector<T> parsed(const std::optional<std::string>& text, std::vector<T> fallback,
                      const char* option, F parse) {
  if (!text) return fallback;
  std::vector<T> out;
  // each parser names the option in its UsageError
  for (const auto& item : list(*text)) out.push_back(parse(item));
  if (out.empty()) throw UsageError(std::string(option) + " needs at least one value");
  return out;
}

// tools/plot_bench.py (Debian's python3-matplotlib) draws the plot from the JSON. Run without a
// shell: the paths are arguments, never parsed.
void plot(const std::filesystem::path& json, const std::filesystem::path& png) {
  const std::string python = "/usr/bin/python3",
                    script = std::string(ILLUM_TOOLS_DIR) + "/plot_bench.py";
  std::vector<std::string> args = {python, script, json.string(), png.string()};
  std::vector<char*> argv;
  for (auto& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  int status = 0;
  if (posix_spawn(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ) != 0 ||
      waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw Error("plotting failed: " + script + " could not draw " + excerpt(png.string()));
}

// The shadow knobs, each swept alone around the defaults, after the frame without shadows and the
// defaults; none given: no sweep. A bias is SLOPE:CONSTANT:NORMAL-OFFSET.
std::vector<ShadowSettings> shadowSweep(const Arguments& a) {
  std::vector<ShadowSettings> sweep;
  const auto add = [&](const ShadowSettings& s) {
    if (std::find(sweep.begin(), sweep.end(), s) == sweep.end()) sweep.push_back(s);
  };
  const auto knob = [&](const char* option, const char* frameOption, auto set) {
    for (const auto& v :
         parsed<std::string>(a.value(option), {}, option, [](const std::string& s) { return s; })) {
      RenderSettings s;
      try {
        apply({frameOption, v}, s);  // the frame option's own checks
      } catch (const UsageError& e) {
        throw UsageError(std::string(option) + ": " + e.what());
      }
      add(set(s.shadows));
    }
  };
  ShadowSettings off;
  off.enabled = false;
  const auto same = [](const ShadowSettings& s) { return s; };
  for (const char* option :
       {"--shadow-resolutions", "--shadow-pcfs", "--shadow-cascades", "--shadow-biases"})
    if (a.value(option) && sweep.empty()) add(off), add(ShadowSettings{});
  knob("--shadow-resolutions", "--shadow-resolution", same);
  knob("--shadow-pcfs", "--shadow-pcf", same);
  knob("--shadow-cascades", "--shadow-cascades", same);
  for (const auto& b : parsed<std::string>(a.value("--shadow-biases"), {}, "--shadow-biases",
                                           [](const std::string& s) { return s; })) {
    const auto first = b.find(':'), second = b.find(':', first + 1);
    if (first == std::string::npos || second == std::string::npos)
      throw UsageError("--shadow-biases: " + excerpt(b) + " is not SLOPE:CONSTANT:NORMAL-OFFSET");
    RenderSettings s;
    apply({"--shadow-slope-bias", b.substr(0, first)}, s);
    apply({"--shadow-constant-bias", b.substr(first + 1, second - first - 1)}, s);
    apply({"--shadow-normal-offset", b.substr(second + 1)}, s);
    add(s.shadows);
  }
  return sweep;
}

}  // namespace

int benchCommand(const std::vector<std::string>& args) {
  const Arguments a = parseArguments(args, commandHelp("bench"));
  if (a.positional().size() != 1) throw UsageError("bench takes one SCENE");
  const auto json = a.value("--json");
  if (!json) throw UsageError("bench needs --json OUT.json");
  bench::Options o;
  o.techniques = parsed<std::string>(
      a.value("--techniques"), bench::techniqueNames(), "--techniques", [](const std::string& s) {
        const auto& names = bench::techniqueNames();
        if (std::find(names.begin(), names.end(), s) == names.end())
          throw UsageError("--techniques: unknown technique " + excerpt(s));
        return s;
      });
  o.lights = parsed<int>(a.value("--lights"), {}, "--lights", [](const std::string& s) {
    return parseWhole(s, "--lights", 1, static_cast<long long>(limits::kLights));
  });
  o.sizes =
      parsed<std::pair<int, int>>(a.value("--sizes"), {{1280, 720}}, "--sizes",
                                  [](const std::string& s) { return parseSize(s, "--sizes"); });
  o.cutoffs =
      parsed<float>(a.value("--cutoffs"), {1.0f / 256.0f}, "--cutoffs", [](const std::string& s) {
        const auto slash = s.find('/');
        const float c = slash == std::string::npos
                            ? parseNumber(s, "--cutoffs", 0.0, 1.0)
                            : parseNumber(s.substr(0, slash), "--cutoffs", 0.0, 1e9) /
                                  parseNumber(s.substr(slash + 1), "--cutoffs", 1e-9, 1e9);
        if (!(c > 0.0f && c <= 1.0f))
          throw UsageError("--cutoffs: " + excerpt(s) + " is outside (0, 1]");
        return c;
      });
  o.hdrFormats = parsed<GLenum>(a.value("--hdrs"), {kHdrAuto}, "--hdrs",
                                [](const std::string& s) { return parseHdrFormat(s); });
  o.normals =
      parsed<NormalEncoding>(a.value("--normals"), {NormalEncoding::Octahedral16}, "--normals",
                             [](const std::string& s) { return parseNormalEncoding(s); });
  o.positions =
      parsed<PositionEncoding>(a.value("--positions"), {PositionEncoding::Rgba32f}, "--positions",
                               [](const std::string& s) { return parsePositionEncoding(s); });
  o.fullLayouts =
      parsed<bool>(a.value("--layouts"), {false}, "--layouts", [](const std::string& s) {
        if (s != "derived" && s != "full")
          throw UsageError("--layouts must be derived or full, not " + excerpt(s));
        return s == "full";
      });
  o.gpuSrgbDecodes =
      parsed<bool>(a.value("--srgb-decodes"), {false}, "--srgb-decodes", [](const std::string& s) {
        if (s != "exact" && s != "gpu")
          throw UsageError("--srgb-decodes must be exact or gpu, not " + excerpt(s));
        return s == "gpu";
      });
  o.supersamples =
      parsed<int>(a.value("--supersamples"), {1}, "--supersamples",
                  [](const std::string& s) { return parseWhole(s, "--supersamples", 1, 16); });
  o.edgeFilters =
      parsed<EdgeFilter>(a.value("--edge-filters"), {EdgeFilter::None}, "--edge-filters",
                         [](const std::string& s) { return parseEdgeFilter(s); });
  o.anisotropies =
      parsed<int>(a.value("--anisotropies"), {1}, "--anisotropies", [](const std::string& s) {
        RenderSettings probe;
        frameOption("--anisotropy").set(probe, s);
        return probe.anisotropy;
      });
  o.shadows = shadowSweep(a);
  o.clock = a.value("--clock").value_or("auto");
  if (o.clock != "auto" && o.clock != "finish" && o.clock != "timer")
    throw UsageError("--clock must be auto|finish|timer");
  o.frames = a.whole("--frames", 1, 10000).value_or(10);
  o.warmup = a.whole("--warmup", 0, 1000).value_or(2);
  o.rounds = a.whole("--rounds", 1, 100).value_or(3);
  const auto backend = Context::parseBackend(a.value("--context").value_or("osmesa"));
  const auto md = a.value("--md"), png = a.value("--plot");
  if (png && extensionOf(*png) != ".png")
    throw UsageError("--plot must name a .png file, not '" + *png + "'");
  std::vector<std::filesystem::path> files = {*json};
  if (md) files.push_back(*md);
  if (png) files.push_back(*png);
  OutputFiles outputs;
  // before the configurations run, which takes minutes
  for (const auto& file : files) outputs.plan(file);

  const Scene scene = loadScene(a);
  outputs.protect(scene.inputs);
  const auto context = Context::create(backend);
  const nlohmann::json results = bench::run(scene, o, context->renderer());
  const auto jsonTemp = outputs.write(
      *json, results.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  if (md) outputs.write(*md, bench::markdown(results));
  if (png) plot(jsonTemp, outputs.reserve(*png));
  outputs.commit();
  log::info("wrote {} configurations to {}", results["results"].size(), *json);
  return 0;
}

}  // namespace illum::cli
