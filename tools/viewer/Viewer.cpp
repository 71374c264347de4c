#include "Viewer.hpp"

#include "Controls.hpp"
#include "context/GlfwWindow.hpp"
#include "gl/ReadPixels.hpp"
#include "render/Renderer.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"
#include "util/OutputFiles.hpp"

#include <fmt/format.h>
#include <chrono>
#include <cstdio>

namespace illum::viewer {

namespace {

float sceneRadius(const Scene& scene) {
  const Bounds b = scene.bounds();
  return b.valid() ? std::max(b.radius(), 1e-3f) : 1.0f;
}

// F12's next file: illum-screenshot-NNN.png in the working folder, never one that exists.
std::filesystem::path nextScreenshot(int& taken) {
  std::filesystem::path file;
  std::error_code ec;
  do file = fmt::format("illum-screenshot-{:03d}.png", taken++);
  while (std::filesystem::exists(std::filesystem::symlink_status(file, ec)));
  return file;
}

// The window's frame as shown (PNG), or the renderer's radiance (EXR), through OutputFiles.
void screenshot(const Renderer& renderer, const Scene& scene, const RenderSettings& s,
                const std::filesystem::path& file) {
  OutputFiles out(scene.inputs);
  out.write(file, file.extension() == ".exr"
                      ? encodeExr(renderer.readHdr())
                      : encodePng(gl::readPixels<std::uint8_t>(0, GL_BACK, s.width, s.height)));
  out.commit();
  log::info("screenshot -> {}", file.string());
}

}  // namespace

void run(Scene& scene, const RenderSettings& initial, const ViewOptions& options) {
  GlfwWindow window(initial.width, initial.height, "illum: " + scene.source);
  Renderer renderer(scene, initial);
  const float radius = sceneRadius(scene);
  const Camera sceneCamera = renderer.camera();
  const float distance = static_cast<float>(glm::length(
      glm::dvec3(sceneCamera.view() * glm::dvec4(glm::dvec3(scene.bounds().center()), 1.0))));
  OrbitCamera camera =
      OrbitCamera::from(sceneCamera, scene.bounds().valid() ? distance : radius * 3.0f);
  ViewerState state{initial};
  state.step = radius * 0.02f;

  window.setCallbacks({[&](int key, int mods) {
                         if (auto action = actionFor(key, mods))
                           apply(*action, state, scene, camera);
                       },
                       [&](double dx, double dy, bool dragging) {
                         if (dragging)
                           camera.orbit(static_cast<float>(dx) * 0.005f,
                                        static_cast<float>(dy) * 0.005f);
                       },
                       [&](double dy) { camera.zoom(static_cast<float>(dy)); }});
  if (options.frames == 0) std::fputs(keyHelp(), stdout);

  float time = options.time;
  double averageMs = 0.0;
  auto last = std::chrono::steady_clock::now(), titled = last;
  int screenshots = 0, frame = 0;
  for (; !window.shouldClose(); ++frame) {
    window.pollEvents();
    if (state.quit) break;
    if (state.help) std::fputs(keyHelp(), stdout), state.help = false;
    if (state.resetCamera)
      camera = OrbitCamera::from(sceneCamera, distance), state.resetCamera = false;

    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last).count();
    last = now;
    averageMs = frame == 0 ? ms : 0.9 * averageMs + 0.1 * ms;
    if (options.frames == 0 && !state.sunPaused)
      time += static_cast<float>(ms / 1000.0) * state.sunSpeed;
    animate(scene, time);

    const auto [w, h] = window.framebufferSize();
    if (w > 0 && h > 0) {
      state.settings.width = w;
      state.settings.height = h;
    }
    renderer.setSettings(state.settings);
    renderer.setCamera(camera.camera());
    renderer.render();
    glBlitNamedFramebuffer(renderer.ldrFramebuffer().id(), 0, 0, 0, state.settings.width,
                           state.settings.height, 0, 0, state.settings.width, state.settings.height,
                           GL_COLOR_BUFFER_BIT, GL_NEAREST);

    const bool last = options.frames > 0 && frame + 1 >= options.frames;
    if (state.screenshot || (last && options.screenshot)) {  // before the swap
      try {
        screenshot(renderer, scene, state.settings,
                   last && options.screenshot ? *options.screenshot : nextScreenshot(screenshots));
      } catch (const Error& e) {
        if (!state.screenshot) throw;  // --screenshot failed: the command fails
        log::error("{}", e.what());
      }
      state.screenshot = false;
    }
    window.swapBuffers();
    if (now - titled > std::chrono::milliseconds(500)) {
      window.setTitle(fmt::format("illum - {:.1f} ms - {} - t {:.1f} s", averageMs,
                                  describe(state, scene), time));
      titled = now;
    }
    if (last) break;
  }
  log::info("{} frames at {}x{}, {:.1f} ms a frame (running average)", frame + 1,
            state.settings.width, state.settings.height, averageMs);
}

}  // namespace illum::viewer
