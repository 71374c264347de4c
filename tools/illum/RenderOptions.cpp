#include "RenderOptions.hpp"

#include "render/Renderer.hpp"
#include "scene/DefaultLight.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"

#include <chrono>

namespace illum::cli {

const std::vector<std::string> kFrameOptions = {
    "--size",    "--path",   "--lighting", "--model",   "--view",      "--exposure", "--tonemap",
    "--ambient", "--cutoff", "--hdr",      "--normals", "--positions", "--context",  "--time"};
const std::vector<std::string> kFrameFlags = {"--no-toon-specular", "--full-gbuffer", "--verbose",
                                              "--unconfined", "--no-default-light"};

Scene loadScene(const Arguments& a, bool pixels) {
  const auto start = std::chrono::steady_clock::now();
  Scene scene = illum::loadScene(a.positional().at(0),
                                 {.confine = !a.flag("--unconfined"), .pixels = pixels});
  log::debug(
      "{}: loaded in {:.0f} ms{}", scene.source,
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count(),
      pixels ? "" : " (image headers only)");
  if (a.flag("--no-default-light")) scene.defaultLight = false;
  // info --json reports it in its JSON, the one thing it prints
  if (addDefaultLight(scene) && !a.flag("--json"))
    log::info(
        "{}: no lights; lit by the default light (directional, fixed to the camera; "
        "--no-default-light turns it off)",
        scene.source);
  return scene;
}

RenderSettings frameSettings(const Arguments& a) {
  RenderSettings s;
  if (auto size = a.size("--size")) std::tie(s.width, s.height) = *size;
  if (auto v = a.value("--path")) s.path = parsePath(*v);
  if (auto v = a.value("--lighting")) s.lighting = parseLighting(*v);
  if (auto v = a.value("--model")) {
    s.model = parseShadingModel(*v);
    if (!s.model) throw UsageError("--model must be phong|blinn-phong|toon, not '" + *v + "'");
  }
  if (auto v = a.value("--view")) s.view = parseView(*v);
  if (auto v = a.number("--exposure", 0.0, 1e6)) s.exposure = *v;
  if (auto v = a.value("--tonemap")) s.tonemap = parseToneMap(*v);
  s.ambient = a.triple("--ambient", 0.0, 1e3);
  if (auto v = a.number("--cutoff", 0.0, 1.0)) s.cutoff = *v;
  if (auto v = a.value("--hdr")) s.hdrFormat = parseHdrFormat(*v);
  if (auto v = a.value("--normals")) s.normals = parseNormalEncoding(*v);
  if (auto v = a.value("--positions")) s.positions = parsePositionEncoding(*v);
  s.fullGBuffer = a.flag("--full-gbuffer");
  s.toonSpecular = !a.flag("--no-toon-specular");
  Renderer::validate(s, 1 << 30);  // the context's own size limit is checked once it exists
  return s;
}

void applySceneDefaults(RenderSettings& settings, const Scene& scene, const Arguments& a) {
  if (!a.value("--path") && scene.defaultPath) settings.path = parsePath(*scene.defaultPath);
  if (!a.value("--model") && scene.defaultModel)
    settings.model = parseShadingModel(*scene.defaultModel);
  Renderer::validate(settings, 1 << 30);
}

}  // namespace illum::cli
