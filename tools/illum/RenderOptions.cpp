#include "RenderOptions.hpp"

#include "FrameOptions.hpp"

#include "render/Renderer.hpp"
#include "scene/DefaultLight.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"

#include <fmt/format.h>
#include <chrono>

namespace illum::cli {

Scene loadScene(const Arguments& a, bool pixels) {
  return loadScene(a, a.positional().at(0), pixels);
}

Scene loadScene(const Arguments& a, const std::filesystem::path& file, bool pixels) {
  const auto start = std::chrono::steady_clock::now();
  Scene scene = illum::loadScene(file, {.confine = !a.flag("--unconfined"), .pixels = pixels});
  log::debug(
      "{}: loaded in {:.0f} ms{}", scene.source,
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count(),
      pixels ? "" : " (image headers only)");
  if (a.flag("--no-default-light")) scene.defaultLight = false;
  if (const auto n = a.whole("--camera", 0, 1 << 20)) {
    if (static_cast<std::size_t>(*n) >= scene.cameras.size())
      throw UsageError(fmt::format(
          "--camera {}: {} has {}", *n, scene.source,
          scene.cameras.empty()
              ? std::string("no glTF cameras")
              : fmt::format("cameras 0 to {} (illum info lists them)", scene.cameras.size() - 1)));
    scene.camera = scene.cameras[static_cast<std::size_t>(*n)];
    scene.cameraIndex = *n;
  }
  if (const auto choice = a.value("--animation")) {
    try {
      scene.animation.playing = chooseClips(scene.animation.clips, *choice);
    } catch (const Error& e) {
      throw UsageError(std::string(e.what()) + " in " + scene.source);
    }
    animate(scene, scene.time);
  }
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
  for (const auto& row : frameOptions())
    if (row.kind == FrameOption::Kind::Flag) {
      if (a.flag(row.option)) row.set(s, "on");
    } else if (auto v = a.value(row.option)) {
      row.set(s, *v);
    }
  s.ambient = a.triple("--ambient", 0.0, 1e3);
  Renderer::validate(s, 1 << 30);  // the context's own size limit is checked once it exists
  return s;
}

void applySceneDefaults(RenderSettings& settings, const Scene& scene, const Arguments& a) {
  if (!a.value("--path") && scene.defaultPath) settings.path = parsePath(*scene.defaultPath);
  if (!a.value("--model") && scene.defaultModel)
    settings.model = parseShadingModel(*scene.defaultModel);
  Renderer::validate(settings, 1 << 30);
  // What shapes the G-buffer or how it is lit does nothing on a forward path: refused, as the
  // G-buffer's views are, rather than ignored.
  if (settings.path == RenderPath::Deferred) return;
  const auto given = [&](const std::string& option) {
    if (option == "--full-gbuffer") return a.flag(option);
    const auto v = a.value(option);
    return v && !(option == "--lighting" && *v == "auto");
  };
  for (const std::string option : {"--lighting", "--normals", "--positions", "--full-gbuffer"})
    if (given(option))
      throw UsageError(option + " is for the G-buffer and needs --path deferred (the " +
                       toString(settings.path) + " path has none)");
}

}  // namespace illum::cli
