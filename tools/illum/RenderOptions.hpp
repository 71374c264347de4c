#pragma once
#include "Arguments.hpp"
#include "frame/RenderSettings.hpp"
#include "scene/SceneFile.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace illum::cli {

RenderSettings frameSettings(const Arguments& a);  // validated, before any scene is loaded
// --unconfined: a scene file may name its glTF files by absolute paths.
Scene loadScene(const Arguments& a, bool pixels = true);
// another file, loaded as `a` says (the viewer's dropped and reloaded files)
Scene loadScene(const Arguments& a, const std::filesystem::path& file, bool pixels = true);
// The time of a frame (--time T, as a scene file's "time").
inline constexpr double kLargestTime = 1e9;
// A scene file's "path" and "model" apply where the command line gave none.
void applySceneDefaults(RenderSettings& settings, const Scene& scene, const Arguments& a);

}  // namespace illum::cli
