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
#include "util/Paths.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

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

// The window's back buffer as shown (PNG), or the renderer's radiance (EXR), into `out`, which
// commits it; never over one of the scene's inputs.
void screenshot(const Renderer& renderer, const Scene& scene, const fs::path& file,
                OutputFiles& out) {
  const RenderSettings& s = renderer.settings();
  out.protect(scene.inputs);
  out.write(file, extensionOf(file) == ".exr"
                      ? encodeExr(renderer.readHdr())
                      : encodePng(gl::readPixels<std::uint8_t>(0, GL_BACK, s.width, s.height)));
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
  const std::string e = extensionOf(file);
  return e == ".gltf" || e == ".glb" || (e == ".json" && extensionOf(file.stem()) == ".scene");
}

// One `illum view`: the window, the scene and its renderer, the panel and what the loop keeps
// between frames. Each step of a frame is a method.
class Session {
public:
  Session(Scene first, const SceneLoader& load, const RenderSettings& initial,
          const ViewOptions& options)
      : options_(options),
        load_(load),
        window_(initial.width, initial.height, "illum: " + first.source),
        scene_(std::make_unique<Scene>(std::move(first))),
        state_{initial},
        passClock_(bench::passClockFor(reinterpret_cast<const char*>(glGetString(GL_RENDERER)))),
        panel_(window_.handle(), passClock_),
        sceneWatch_(scene_->inputs),
        shaderWatch_(options.shaderFolder ? FileWatch::shaderFiles(*options.shaderFolder)
                                          : std::vector<fs::path>{}) {
    state_.panel = options.ui;
    state_.time = options.time.value_or(scene_->time);
    state_.step = stepOf(*scene_);
    state_.settings.thumbnails = state_.panel;
    renderer_ = std::make_unique<Renderer>(*scene_, state_.settings);
    home_ = framing(*scene_, *renderer_);
    camera_ = home_.orbit();
    good_ = state_.settings;
    files_.source = scene_->source;
    files_.watched = sceneWatch_.files().size() + shaderWatch_.files().size();
    sourceFile_ = sourceJson(*scene_);
    log::debug("watching {} files for changes", files_.watched);
    window_.setCallbacks({[this](int key, int mods) { onKey(key, mods); },
                          [this](double dx, double dy, bool dragging) {
                            if (dragging && !panelHasMouse())
                              camera_.orbit(static_cast<float>(dx) * 0.005f,
                                            static_cast<float>(dy) * 0.005f);
                          },
                          [this](double dy) {
                            if (!panelHasMouse()) camera_.zoom(static_cast<float>(dy));
                          },
                          [this](const std::string& path) { dropped_ = path; }});
  }

  void run() {
    if (options_.frames == 0) std::fputs(keyHelp(), stdout);
    if (options_.input && options_.frames > 0 && options_.input->lastFrame() >= options_.frames)
      log::warn("--input: the events after frame {} never happen (--frames {}; the last is at {})",
                options_.frames - 1, options_.frames, options_.input->lastFrame());
    auto last = Clock::now(), titled = last;
    for (; !window_.shouldClose(); ++frame_) {
      window_.pollEvents();
      const bool held = holds();
      if (!held) playInput();
      if (state_.quit) break;
      requests();
      watch();
      const auto now = Clock::now();
      const double ms = std::chrono::duration<double, std::milli>(now - last).count();
      last = now;
      averageMs_ = frame_ == 0 ? ms : 0.9 * averageMs_ + 0.1 * ms;
      if (options_.frames == 0 && !state_.sunPaused)
        // within --time's range: a saved "time" loads back
        state_.time = std::clamp(state_.time + static_cast<float>(ms / 1000.0) * state_.sunSpeed,
                                 -1e9f, 1e9f);
      animate(*scene_, state_.time);
      // --exposure auto adapts as an eye does; a scripted run (--frames) exposes each frame for
      // itself, as `render` does, so that its screenshots do not depend on the machine's speed
      if (options_.frames == 0) renderer_->adaptExposure(ms / 1000.0);
      render();
      const bool end = !held && options_.frames > 0 && frame_ + 1 >= options_.frames;
      if (state_.screenshot || (end && options_.screenshot)) takeScreenshot(end);
      if (state_.panel)
        drawPanel(held);
      else if (options_.input && !held)
        options_.input->pointerAt(frame_, {});  // a click on a hidden panel is an error
      if (end && options_.screenshotUi)
        screenshot(*renderer_, *scene_, *options_.screenshotUi, outputs_);
      window_.swapBuffers();
      if (now - titled > std::chrono::milliseconds(500)) {
        window_.setTitle(fmt::format("illum - {:.1f} ms - {} - t {:.1f} s", averageMs_,
                                     describe(state_, *scene_), state_.time));
        titled = now;
      }
      if (end) {
        // --screenshot and --screenshot-ui: both, or neither.
        outputs_.commit();
        for (const auto* shot : {&options_.screenshot, &options_.screenshotUi})
          if (*shot) log::info("screenshot -> {}", (*shot)->string());
        break;
      }
      if (held) {  // the same frame again, until its file exists
        --frame_;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
    log::info("{} frames at {}x{}, {:.1f} ms a frame (running average){}", frame_ + 1,
              state_.settings.width, state_.settings.height, averageMs_,
              panelFrames_ ? fmt::format(", the panel {:.1f} ms of it and its thumbnails {:.1f} ms",
                                         panelMs_ / panelFrames_, thumbnailMs_ / panelFrames_)
                           : "");
  }

private:
  void onKey(int key, int mods) {
    if (state_.panel && panel_.typing()) return;
    if (auto action = actionFor(key, mods)) apply(*action, state_, *scene_, camera_);
  }
  bool panelHasMouse() const { return state_.panel && panel_.wantsMouse(); }

  void report(std::string message, bool error) {
    (error ? log::error("{}", message) : log::info("{}", message));
    files_.message = std::move(message), files_.error = error;
  }

  // An input script's `wait FILE` at this frame: held until the file exists, a minute at most.
  bool holds() {
    const auto awaited = options_.input ? options_.input->waitAt(frame_) : std::nullopt;
    const bool held = awaited && !fs::exists(*awaited);
    if (!held) {
      heldSince_.reset();
    } else if (!heldSince_) {
      heldSince_ = Clock::now();
      log::debug("--input: frame {} waits for {}", frame_, awaited->string());
    } else if (Clock::now() - *heldSince_ > std::chrono::minutes(1)) {
      throw Error(
          fmt::format("--input: frame {} waited a minute for {}", frame_, awaited->string()));
    }
    return held;
  }

  void playInput() {
    if (!options_.input) return;
    for (const auto& [key, mods] : options_.input->keysAt(frame_)) onKey(key, mods);
    for (const auto& file : options_.input->dropsAt(frame_)) dropped_ = file;
  }

  // What keys and widgets asked for outside the frame's settings.
  void requests() {
    if (state_.help) std::fputs(keyHelp(), stdout), state_.help = false;
    if (state_.resetCamera) camera_ = home_.orbit(), state_.resetCamera = false;
    if (!state_.save) return;
    state_.save = false;
    try {
      report("saved " + saveScene(*scene_, sourceFile_, camera_.camera(), state_.time,
                                  state_.lightScale, fs::current_path(),
                                  [this](const fs::path& f) { return load_(f, false); })
                            .string(),
             false);
    } catch (const std::exception& e) {
      report(e.what(), true);
    }
  }

  void watch() {
    if (shaderWatch_.changed()) {
      readShadersFrom(options_.shaderFolder);
      reload(std::nullopt);
    }
    if (dropped_)
      reload(*dropped_), dropped_.reset();
    else if (sceneWatch_.changed())
      reload(fs::path(scene_->source));
  }

  // Loads `file` (or, without one, rebuilds the frame of the scene shown) and renders it once, so
  // that every program it needs compiles, before anything changes: a failure keeps what runs.
  void reload(const std::optional<fs::path>& file) {
    try {
      if (file && !isScene(*file))
        throw Error(file->string() + ": not a scene (.gltf, .glb or .scene.json)");
      std::unique_ptr<Scene> next = file ? std::make_unique<Scene>(load_(*file, true)) : nullptr;
      const bool other = next && next->source != scene_->source;  // with a camera of its own
      const float lightScale = other ? 1.0f : state_.lightScale;  // L's count, kept over a reload
      if (next && !next->generators.empty() && lightScale != 1.0f)
        regenerateLights(*next, lightScale);
      if (next) animate(*next, state_.time);
      auto nextSource = next ? sourceJson(*next) : sourceFile_;
      auto r = std::make_unique<Renderer>(next ? *next : *scene_, state_.settings);
      const Framing nextHome = other ? framing(*next, *r) : home_;
      const OrbitCamera nextCamera = other ? nextHome.orbit() : camera_;
      r->setCamera(nextCamera.camera());
      r->render();
      // Nothing below throws: the new renderer first, as it holds the new scene.
      renderer_ = std::move(r);
      sourceFile_ = std::move(nextSource);
      if (next) {
        scene_ = std::move(next);
        state_.lightScale = lightScale;
        sceneWatch_ = FileWatch(scene_->inputs);
        state_.light =
            std::min(state_.light, scene_->lights.empty() ? 0 : scene_->lights.size() - 1);
      }
      if (other) {
        home_ = nextHome, camera_ = nextCamera;
        state_.step = stepOf(*scene_);
        window_.setTitle("illum: " + scene_->source);
      }
      files_.source = scene_->source;
      files_.watched = sceneWatch_.files().size() + shaderWatch_.files().size();
      report(other  ? scene_->source + ": opened"
             : file ? scene_->source + ": reloaded"
                    : "shaders reloaded",
             false);
    } catch (const std::exception& e) {
      report(std::string(e.what()) + " (the last good scene keeps running)", true);
    }
  }

  // The frame, blitted to the window's back buffer.
  void render() {
    const auto [w, h] = window_.framebufferSize();
    if (w > 0 && h > 0) state_.settings.width = w, state_.settings.height = h;
    state_.settings.thumbnails = state_.panel;
    renderer_->setPassTiming(state_.panel ? passClock_ : Renderer::PassClock::Off);
    try {
      renderer_->setSettings(state_.settings);
      renderer_->setCamera(camera_.camera());
      renderer_->render();
      good_ = state_.settings;
    } catch (const std::exception& e) {  // settings this frame cannot have (targets too large, say)
      report(e.what(), true);
      state_.settings = good_;
      renderer_->setSettings(good_);  // its sources are the ones `good_` rendered from
      renderer_->render();
    }
    const RenderSettings& s = renderer_->settings();
    glBlitNamedFramebuffer(renderer_->ldrFramebuffer().id(), 0, 0, 0, s.width, s.height, 0, 0,
                           s.width, s.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }

  // F12's, and --screenshot's at the end: before the panel and the swap. F12's failure is shown
  // and the viewer goes on; --screenshot's fails the command.
  void takeScreenshot(bool end) {
    if (state_.screenshot) {
      state_.screenshot = false;
      try {
        OutputFiles out(options_.inputs);
        const fs::path file = nextScreenshot(screenshots_);
        screenshot(*renderer_, *scene_, file, out);
        out.commit();
        log::info("screenshot -> {}", file.string());
      } catch (const Error& e) {
        report(e.what(), true);
      }
    }
    if (end && options_.screenshot) screenshot(*renderer_, *scene_, *options_.screenshot, outputs_);
  }

  void drawPanel(bool held) {
    std::vector<Renderer::PassTime> times = renderer_->passTimes();
    const auto start = Clock::now();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const auto pointer = options_.input && !held
                             ? options_.input->pointerAt(frame_, panel_.widgets())
                             : std::nullopt;
    panel_.draw(state_, *scene_, camera_, *renderer_, files_, pointer);
    if (panel_.width() != panelWidth_)
      log::debug("panel: x in [0, {:.0f}) of the window", panelWidth_ = panel_.width());
    if (passClock_ == Renderer::PassClock::Finish) glFinish();
    times.push_back({"Panel", msSince(start)});
    if (frame_ > 0) {  // past the first, which compiles the shaders
      for (const auto& t : times) {
        if (t.pass == std::string_view("Panel")) panelMs_ += t.ms, ++panelFrames_;
        if (t.pass == std::string_view("ThumbnailPass")) thumbnailMs_ += t.ms;
      }
    }
    panel_.record(std::move(times));
  }

  const ViewOptions& options_;
  OutputFiles ownOutputs_;
  OutputFiles& outputs_ = options_.outputs ? *options_.outputs : ownOutputs_;  // --screenshot's
  const SceneLoader& load_;
  GlfwWindow window_;
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<Renderer> renderer_;  // holds *scene_: made after it, replaced before it
  ViewerState state_;
  RenderSettings good_;  // the last settings that rendered
  Framing home_{};       // R's camera
  OrbitCamera camera_;
  Renderer::PassClock passClock_;
  Panel panel_;
  FilesStatus files_;
  std::optional<nlohmann::json> sourceFile_;  // the scene file as loaded, for Ctrl+S
  FileWatch sceneWatch_, shaderWatch_;
  std::optional<fs::path> dropped_;
  std::optional<Clock::time_point> heldSince_;
  int frame_ = 0, screenshots_ = 0, panelFrames_ = 0;
  float panelWidth_ = 0.0f;                                     // logged when it changes
  double averageMs_ = 0.0, panelMs_ = 0.0, thumbnailMs_ = 0.0;  // the panel's over panelFrames_
};

}  // namespace

void run(Scene scene, const SceneLoader& load, const RenderSettings& settings,
         const ViewOptions& options) {
  Session(std::move(scene), load, settings, options).run();
}

}  // namespace illum::viewer
