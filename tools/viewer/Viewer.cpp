#include "Viewer.hpp"

#include "Controls.hpp"
#include "FileWatch.hpp"
#include "Panel.hpp"
#include "SceneSave.hpp"
#include "context/GlfwWindow.hpp"
#include "gl/ReadPixels.hpp"
#include "gpu/ShaderSources.hpp"
#include "render/Renderer.hpp"
#include "scene/SceneFile.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"
#include "util/OutputFiles.hpp"

#include <fmt/format.h>
#include <chrono>
#include <cstdio>
#include <memory>

namespace illum::viewer {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// F12's next file: illum-screenshot-NNN.png in the working folder, never one that exists.
fs::path nextScreenshot(int& taken) {
  fs::path file;
  std::error_code ec;
  do file = fmt::format("illum-screenshot-{:03d}.png", taken++);
  while (fs::exists(fs::symlink_status(file, ec)));
  return file;
}

// The window's back buffer as shown (PNG), or the renderer's radiance (EXR), through OutputFiles.
void screenshot(const Renderer& renderer, const Scene& scene, const fs::path& file) {
  const RenderSettings& s = renderer.settings();
  OutputFiles out(scene.inputs);
  out.write(file, file.extension() == ".exr"
                      ? encodeExr(renderer.readHdr())
                      : encodePng(gl::readPixels<std::uint8_t>(0, GL_BACK, s.width, s.height)));
  out.commit();
  log::info("screenshot -> {}", file.string());
}

// The orbit camera that takes over the scene's camera, about the scene's centre.
struct Framing {
  Camera camera;
  float distance;
  OrbitCamera orbit() const { return OrbitCamera::from(camera, distance); }
};
Framing framing(const Scene& scene, const Renderer& renderer) {
  const Bounds b = scene.bounds();
  const float radius = b.valid() ? std::max(b.radius(), 1e-3f) : 1.0f;
  const Camera c = renderer.camera();
  const float distance =
      b.valid() ? static_cast<float>(
                      glm::length(glm::dvec3(c.view() * glm::dvec4(glm::dvec3(b.center()), 1.0))))
                : radius * 3.0f;
  return {c, distance};
}

float stepOf(const Scene& scene) {
  const Bounds b = scene.bounds();
  return (b.valid() ? std::max(b.radius(), 1e-3f) : 1.0f) * 0.02f;
}

bool isScene(const fs::path& file) {
  const std::string name = file.filename().string();
  return file.extension() == ".gltf" || file.extension() == ".glb" || name.ends_with(".scene.json");
}

std::vector<fs::path> shaderFiles(const std::optional<fs::path>& folder) {
  return folder ? FileWatch::shaderFiles(*folder) : std::vector<fs::path>{};
}

}  // namespace

void run(Scene first, const SceneLoader& load, const RenderSettings& initial,
         const ViewOptions& options) {
  GlfwWindow window(initial.width, initial.height, "illum: " + first.source);
  auto scene = std::make_unique<Scene>(std::move(first));
  ViewerState state{initial};
  state.panel = options.ui;
  state.time = options.time;
  state.step = stepOf(*scene);
  state.settings.thumbnails = state.panel;
  auto renderer = std::make_unique<Renderer>(*scene, state.settings);
  Framing home = framing(*scene, *renderer);
  OrbitCamera camera = home.orbit();
  Panel panel(window.handle());
  const auto passClock =
      bench::passClockFor(reinterpret_cast<const char*>(glGetString(GL_RENDERER)));

  FilesStatus files;
  files.source = scene->source;
  std::optional<nlohmann::json> sourceFile = sourceJson(*scene);  // for Ctrl+S
  FileWatch sceneWatch(scene->inputs), shaderWatch(shaderFiles(options.shaderFolder));
  files.watched = sceneWatch.files().size() + shaderWatch.files().size();
  log::debug("watching {} files for changes", files.watched);
  std::optional<fs::path> dropped;

  const auto onKey = [&](int key, int mods) {
    if (state.panel && panel.typing()) return;
    if (auto action = actionFor(key, mods)) apply(*action, state, *scene, camera);
  };
  const auto panelHasMouse = [&] { return state.panel && panel.wantsMouse(); };
  window.setCallbacks({onKey,
                       [&](double dx, double dy, bool dragging) {
                         if (dragging && !panelHasMouse())
                           camera.orbit(static_cast<float>(dx) * 0.005f,
                                        static_cast<float>(dy) * 0.005f);
                       },
                       [&](double dy) {
                         if (!panelHasMouse()) camera.zoom(static_cast<float>(dy));
                       },
                       [&](const std::string& path) { dropped = path; }});
  if (options.frames == 0) std::fputs(keyHelp(), stdout);
  if (state.panel) log::debug("panel: x in [0, {:.0f}) of the window", Panel::kWidth);

  const auto report = [&](std::string message, bool error) {
    (error ? log::error("{}", message) : log::info("{}", message));
    files.message = std::move(message), files.error = error;
  };
  // Loads `file` (or, without one, rebuilds the frame of the scene shown) and renders it once, so
  // that every program it needs compiles, before anything changes: a failure keeps what runs.
  const auto reload = [&](const std::optional<fs::path>& file) {
    try {
      if (file && !isScene(*file))
        throw Error(file->string() + ": not a scene (.gltf, .glb or .scene.json)");
      std::unique_ptr<Scene> next = file ? std::make_unique<Scene>(load(*file)) : nullptr;
      const bool other = next && next->source != scene->source;  // with a camera of its own
      if (other) state.lightScale = 1.0f;
      if (next && !next->generators.empty() && state.lightScale != 1.0f)
        regenerateLights(*next, state.lightScale);  // L's count, kept over a reload
      if (next) animate(*next, state.time);
      auto nextSource = next ? sourceJson(*next) : sourceFile;
      auto r = std::make_unique<Renderer>(next ? *next : *scene, state.settings);
      const Framing nextHome = other ? framing(*next, *r) : home;
      const OrbitCamera nextCamera = other ? nextHome.orbit() : camera;
      r->setCamera(nextCamera.camera());
      r->render();
      renderer = std::move(r);
      sourceFile = std::move(nextSource);
      if (next) {
        scene = std::move(next);
        sceneWatch = FileWatch(scene->inputs);
        state.light = std::min(state.light, scene->lights.empty() ? 0 : scene->lights.size() - 1);
      }
      if (other) {
        home = nextHome, camera = nextCamera;
        state.step = stepOf(*scene);
        window.setTitle("illum: " + scene->source);
      }
      files.source = scene->source;
      files.watched = sceneWatch.files().size() + shaderWatch.files().size();
      report(other  ? scene->source + ": opened"
             : file ? scene->source + ": reloaded"
                    : "shaders reloaded",
             false);
    } catch (const std::exception& e) {
      report(std::string(e.what()) + " (the last good scene keeps running)", true);
    }
  };

  double averageMs = 0.0;
  auto last = Clock::now(), titled = last;
  int screenshots = 0, frame = 0, panelFrames = 0;
  double panelCost = 0.0, thumbnailCost = 0.0;  // over panelFrames frames
  RenderSettings good = state.settings;         // the last settings that rendered
  std::optional<Clock::time_point> heldSince;   // an input script's `wait FILE` holds this frame
  for (; !window.shouldClose(); ++frame) {
    window.pollEvents();
    const auto awaited = options.input ? options.input->waitAt(frame) : std::nullopt;
    const bool held = awaited && !fs::exists(*awaited);
    if (!held) {
      heldSince.reset();
    } else if (!heldSince) {
      heldSince = Clock::now();
      log::debug("--input: frame {} waits for {}", frame, awaited->string());
    } else if (Clock::now() - *heldSince > std::chrono::minutes(1)) {
      throw Error(
          fmt::format("--input: frame {} waited a minute for {}", frame, awaited->string()));
    }
    if (options.input && !held) {
      for (const auto& [key, mods] : options.input->keysAt(frame)) onKey(key, mods);
      for (const auto& file : options.input->dropsAt(frame)) dropped = file;
    }
    if (state.quit) break;
    if (state.help) std::fputs(keyHelp(), stdout), state.help = false;
    if (state.resetCamera) camera = home.orbit(), state.resetCamera = false;
    if (state.save) {
      try {
        const auto file =
            saveScene(*scene, sourceFile, camera.camera(), state.time, state.lightScale);
        report("saved " + file.string(), false);
      } catch (const std::exception& e) {
        report(e.what(), true);
      }
      state.save = false;
    }
    if (shaderWatch.changed()) {
      readShadersFrom(options.shaderFolder);
      reload(std::nullopt);
    }
    if (dropped)
      reload(*dropped), dropped.reset();
    else if (sceneWatch.changed())
      reload(fs::path(scene->source));

    const auto now = Clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last).count();
    last = now;
    averageMs = frame == 0 ? ms : 0.9 * averageMs + 0.1 * ms;
    if (options.frames == 0 && !state.sunPaused)
      state.time += static_cast<float>(ms / 1000.0) * state.sunSpeed;
    animate(*scene, state.time);

    const auto [w, h] = window.framebufferSize();
    if (w > 0 && h > 0) state.settings.width = w, state.settings.height = h;
    state.settings.thumbnails = state.panel;
    renderer->setPassTiming(state.panel ? passClock : Renderer::PassClock::Off);
    try {
      renderer->setSettings(state.settings);
      renderer->setCamera(camera.camera());
      renderer->render();
      good = state.settings;
    } catch (const std::exception& e) {  // settings this frame cannot have (targets too large, say)
      report(e.what(), true);
      state.settings = good;
      renderer->setSettings(good);  // its sources are the ones `good` rendered from
      renderer->render();
    }
    const RenderSettings& s = renderer->settings();
    glBlitNamedFramebuffer(renderer->ldrFramebuffer().id(), 0, 0, 0, s.width, s.height, 0, 0,
                           s.width, s.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);

    const bool end = !held && options.frames > 0 && frame + 1 >= options.frames;
    if (state.screenshot || (end && options.screenshot)) {  // before the panel and the swap
      try {
        screenshot(*renderer, *scene,
                   end && options.screenshot ? *options.screenshot : nextScreenshot(screenshots));
      } catch (const Error& e) {
        if (!state.screenshot) throw;  // --screenshot failed: the command fails
        report(e.what(), true);
      }
      state.screenshot = false;
    }
    std::vector<Renderer::PassTime> times = renderer->passTimes();
    if (state.panel) {
      const auto start = Clock::now();
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      const auto pointer =
          options.input && !held ? options.input->pointerAt(frame, panel.widgets()) : std::nullopt;
      panel.draw(state, *scene, camera, *renderer, files, pointer);
      if (passClock == Renderer::PassClock::Finish) glFinish();
      times.push_back({"Panel", msSince(start)});
      if (frame > 0)  // past the first, which compiles the shaders
        for (const auto& t : times)
          if (t.pass == std::string_view("Panel"))
            panelCost += t.ms, ++panelFrames;
          else if (t.pass == std::string_view("ThumbnailPass"))
            thumbnailCost += t.ms;
      panel.record(std::move(times));
    }
    if (end && options.screenshotUi) screenshot(*renderer, *scene, *options.screenshotUi);
    window.swapBuffers();
    if (now - titled > std::chrono::milliseconds(500)) {
      window.setTitle(fmt::format("illum - {:.1f} ms - {} - t {:.1f} s", averageMs,
                                  describe(state, *scene), state.time));
      titled = now;
    }
    if (end) break;
    if (held) --frame;  // the same frame again, until its file exists
  }
  log::info("{} frames at {}x{}, {:.1f} ms a frame (running average){}", frame + 1,
            state.settings.width, state.settings.height, averageMs,
            panelFrames ? fmt::format(", the panel {:.1f} ms of it and its thumbnails {:.1f} ms",
                                      panelCost / panelFrames, thumbnailCost / panelFrames)
                        : "");
}

}  // namespace illum::viewer
