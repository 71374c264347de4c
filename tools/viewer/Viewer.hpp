#pragma once
#include "frame/RenderSettings.hpp"
#include "scene/Scene.hpp"

#include <filesystem>
#include <optional>

namespace illum::viewer {

struct ViewOptions {
  float time = 0.0f;  // the scene's clock at the start
  int frames = 0;     // > 0: render this many frames at `time`, then close
  // with `frames`: the last frame, as shown (.png) or as radiance (.exr)
  std::optional<std::filesystem::path> screenshot;
};

// Opens a window on `scene` and runs it until closed (or for `frames` frames).
void run(Scene& scene, const RenderSettings& settings, const ViewOptions& options);

}  // namespace illum::viewer
