#include "Arguments.hpp"
#include "Commands.hpp"
#include "bench/Bench.hpp"
#include "render/RenderSettings.hpp"
#include "context/Context.hpp"
#include "scene/SceneFile.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace illum::cli {

namespace {

std::vector<std::string> list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

template <class T, class F>
std::vector<T> parsed(const std::optional<std::string>& text, std::vector<T> fallback, const char* option, F parse) {
  if (!text) return fallback;
  std::vector<T> out;
  for (const auto& item : list(*text)) {
    try {
      out.push_back(parse(item));
    } catch (const std::exception&) {
      throw UsageError(std::string(option) + ": '" + item + "' is not valid");
    }
  }
  if (out.empty()) throw UsageError(std::string(option) + " needs at least one value");
  return out;
}

void writeText(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw Error("cannot write '" + file.string() + "'");
}

}  // namespace

int benchCommand(const std::vector<std::string>& args) {
  const Arguments a(args, {"--json", "--md", "--plot", "--techniques", "--lights", "--sizes", "--cutoffs", "--hdrs", "--normals", "--positions", "--layouts", "--clock", "--frames", "--warmup", "--context"}, {});
  if (a.positional().size() != 1) throw UsageError("bench takes one SCENE");
  const auto json = a.value("--json");
  if (!json) throw UsageError("bench needs --json OUT.json");
  bench::Options o;
  o.techniques = parsed<std::string>(a.value("--techniques"), bench::techniqueNames(), "--techniques", [](const std::string& s) {
    const auto& names = bench::techniqueNames();
    if (std::find(names.begin(), names.end(), s) == names.end()) throw UsageError("unknown technique");
    return s;
  });
  o.lights = parsed<int>(a.value("--lights"), {}, "--lights", [](const std::string& s) {
    const int n = std::stoi(s);
    if (n < 1 || n > 1 << 20) throw UsageError("out of range");
    return n;
  });
  o.sizes = parsed<std::pair<int, int>>(a.value("--sizes"), {{1280, 720}}, "--sizes", [](const std::string& s) {
    int w = 0, h = 0;
    if (std::sscanf(s.c_str(), "%dx%d", &w, &h) != 2 || w < 1 || h < 1 || w > 16384 || h > 16384) throw UsageError("bad size");
    return std::pair(w, h);
  });
  o.cutoffs = parsed<float>(a.value("--cutoffs"), {1.0f / 256.0f}, "--cutoffs", [](const std::string& s) {
    const float c = s.find('/') != std::string::npos ? std::stof(s.substr(0, s.find('/'))) / std::stof(s.substr(s.find('/') + 1)) : std::stof(s);
    if (!(c > 0.0f && c <= 1.0f)) throw UsageError("out of range");
    return c;
  });
  o.hdrFormats = parsed<GLenum>(a.value("--hdrs"), {GL_RGBA16F}, "--hdrs", [](const std::string& s) { return parseHdrFormat(s); });
  o.normals = parsed<NormalEncoding>(a.value("--normals"), {NormalEncoding::Rgba16f}, "--normals", [](const std::string& s) { return parseNormalEncoding(s); });
  o.positions = parsed<PositionEncoding>(a.value("--positions"), {PositionEncoding::Rgba32f}, "--positions", [](const std::string& s) { return parsePositionEncoding(s); });
  o.fullLayouts = parsed<bool>(a.value("--layouts"), {false}, "--layouts", [](const std::string& s) {
    if (s != "derived" && s != "full") throw UsageError("derived or full");
    return s == "full";
  });
  o.clock = a.value("--clock").value_or("auto");
  if (o.clock != "auto" && o.clock != "finish" && o.clock != "timer") throw UsageError("--clock must be auto|finish|timer");
  o.frames = static_cast<int>(a.number("--frames").value_or(10.0f));
  o.warmup = static_cast<int>(a.number("--warmup").value_or(2.0f));
  if (o.frames < 1 || o.frames > 10000 || o.warmup < 0 || o.warmup > 1000) throw UsageError("--frames must be 1..10000, --warmup 0..1000");
  const auto backend = Context::parseBackend(a.value("--context").value_or("osmesa"));

  const Scene scene = loadScene(a.positional()[0]);
  const auto context = Context::create(backend);
  const nlohmann::json results = bench::run(scene, o, context->renderer());
  writeText(*json, results.dump(2) + "\n");
  if (auto md = a.value("--md")) writeText(*md, bench::markdown(results));
  if (auto plot = a.value("--plot")) {
    // The plot is drawn from the JSON by tools/plot_bench.py (Debian's python3-matplotlib).
    const std::string command = "/usr/bin/python3 '" + std::string(ILLUM_TOOLS_DIR) + "/plot_bench.py' '" + *json + "' '" + *plot + "'";
    if (std::system(command.c_str()) != 0) throw Error("plotting failed: " + command);
  }
  log::info("wrote {} configurations to {}", results["results"].size(), *json);
  return 0;
}

}  // namespace illum::cli
