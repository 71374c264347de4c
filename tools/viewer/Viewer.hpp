#pragma once
#include "InputScript.hpp"
#include "frame/RenderSettings.hpp"
#include "scene/Scene.hpp"
#include "util/OutputFiles.hpp"

#include <filesystem>
#include <functional>
#include <optional>

namespace illum::viewer {

struct ViewOptions {
  std::optional<float> time;  // the scene's clock at the start (--time); else the scene's own
  int frames = 0;             // > 0: render this many frames at `time`, then close
  // with `frames`: the last frame as rendered (.png) or as radiance (.exr), without the panel
  std::optional<std::filesystem::path> screenshot;
  std::optional<std::filesystem::path> screenshotUi;  // with `frames`: the window, panel and all
  bool ui = true;                                     // the panel shows (F1 toggles it)
  std::optional<InputScript> input;                   // synthetic input, by frame
  // Where --screenshot and --screenshot-ui are planned, written and, after the last frame,
  // committed together; `inputs` are files besides the scene's that no screenshot may replace
  // (the --input script).
  OutputFiles* outputs = nullptr;
  std::vector<std::filesystem::path> inputs;
  // Shaders whose change on disk rebuilds the frame from them (readShadersFrom).
  std::optional<std::filesystem::path> shaderFolder;
};

// How the viewer loads a scene: a dropped file, or its own source again when that changes (with its
// images' pixels), or Ctrl+S's file to check that it loads back (without: nothing there needs a
// texel).
using SceneLoader = std::function<Scene(const std::filesystem::path&, bool pixels)>;

// Opens a window on `scene` and runs it until closed (or for `frames` frames).
void run(Scene scene, const SceneLoader& load, const RenderSettings& settings,
         const ViewOptions& options);

}  // namespace illum::viewer
