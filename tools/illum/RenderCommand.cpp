#include "Arguments.hpp"
#include "Commands.hpp"
#include "context/Context.hpp"
#include "render/Renderer.hpp"
#include "scene/GltfLoader.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"

#include <chrono>
#include <filesystem>

namespace illum::cli {

namespace {

const std::vector<std::string> kValued = {"-o", "--size", "--path", "--model", "--view", "--exposure",
                                          "--tonemap", "--ambient", "--cutoff", "--context"};
const std::vector<std::string> kFlags = {"--no-toon-specular", "--verbose"};

RenderSettings settingsFrom(const Arguments& a) {
  RenderSettings s;
  if (auto size = a.size("--size")) std::tie(s.width, s.height) = *size;
  if (auto v = a.value("--path")) s.path = parsePath(*v);
  if (auto v = a.value("--model")) {
    s.model = parseShadingModel(*v);
    if (!s.model) throw UsageError("--model must be phong|blinn-phong|toon, not '" + *v + "'");
  }
  if (auto v = a.value("--view")) s.view = parseView(*v);
  if (auto v = a.number("--exposure")) s.exposure = *v;
  if (auto v = a.value("--tonemap")) s.tonemap = parseToneMap(*v);
  s.ambient = a.triple("--ambient");
  if (auto v = a.number("--cutoff")) s.cutoff = *v;
  s.toonSpecular = !a.flag("--no-toon-specular");
  Renderer::validate(s, 1 << 30);  // the context's own size limit is checked once it exists
  return s;
}

}  // namespace

int renderCommand(const std::vector<std::string>& args) {
  const Arguments a(args, kValued, kFlags);
  if (a.flag("--verbose")) log::setLevel(log::Level::Debug);
  if (a.positional().size() != 1) throw UsageError("render takes one SCENE");
  const auto out = a.value("-o");
  if (!out) throw UsageError("render needs -o OUT.png or -o OUT.exr");
  const std::filesystem::path output(*out);
  const bool exr = output.extension() == ".exr";
  if (!exr && output.extension() != ".png") throw UsageError("-o must name a .png or .exr file, not '" + *out + "'");
  const RenderSettings settings = settingsFrom(a);
  if (exr && settings.gbufferView())
    throw UsageError("--view " + std::string(toString(settings.view)) + " is not radiance: write it to a .png");
  const auto backend = Context::parseBackend(a.value("--context").value_or("osmesa"));

  const Scene scene = loadGltf(a.positional()[0]);
  if (scene.lights.empty()) log::warn("{}: the scene has no lights; only emissive and ambient light it", scene.source);
  const auto context = Context::create(backend);
  Renderer renderer(scene, settings);
  const auto start = std::chrono::steady_clock::now();
  renderer.render();
  glFinish();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  exr ? writeExr(renderer.readHdr(), output) : writePng(renderer.readLdr(), output);
  log::info("{}: {}x{} {} {}, first frame {:.1f} ms with shader compilation, {:.1f} MiB of render targets -> {}", scene.source, settings.width,
            settings.height, toString(settings.path), toString(settings.view), ms,
            static_cast<double>(renderer.targets().bytes()) / (1 << 20), output.string());
  return 0;
}

}  // namespace illum::cli
