#pragma once
#include "scene/Scene.hpp"
#include "scene/SceneFile.hpp"

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>

namespace illum::viewer {

// The scene file a scene came from, as it reads now (nullopt for a glTF file): taken when the scene
// loads, so that Ctrl+S writes the objects of the scene shown even after a broken edit.
std::optional<nlohmann::json> sourceJson(const Scene& scene);

// Ctrl+S: the scene as the viewer shows it, as a scene file that loads back to the same camera and
// lights. Its objects are the source's (`source`: its scene file; a glTF source is its one object),
// placed without their own lights; `lights` lists every light as it is now, the generators as the
// source wrote them (their counts x `lightScale`); the sun, ambient and materials stay as the
// source has them (a glTF source's extras.illum.ambient is written as the scene's ambient); `time`
// is the clock. Not written: the default light (it comes back by itself) and the sun's light. Scene
// files have no orthographic camera: one is written as a perspective camera. `folder`: where the
// file goes, which a glTF source's path is relative to.
nlohmann::json savedScene(const Scene& scene, const std::optional<nlohmann::json>& source,
                          const Camera& camera, float time, float lightScale,
                          const std::filesystem::path& folder);

// Writes savedScene as SOURCE.view-NNN.scene.json with the first NNN whose file does not exist,
// and returns the file: beside a scene file source (its target, for a link), whose objects' paths
// are relative to its folder; for a glTF source into `workingFolder`, not into the model's folder
// (an asset library's), naming the glTF by a relative path. The file is loaded back with `load`
// before it takes its name: a scene the loader would refuse (a glTF camera wider than a scene
// file's, a light beyond its ranges) is not saved. Throws Error naming the file and the problem
// when it cannot be written or would not load.
using LoadBack = std::function<Scene(const std::filesystem::path&)>;
std::filesystem::path saveScene(
    const Scene& scene, const std::optional<nlohmann::json>& source, const Camera& camera,
    float time, float lightScale, const std::filesystem::path& workingFolder,
    const LoadBack& load = [](const std::filesystem::path& file) {
      return loadScene(file, {.pixels = false});
    });

}  // namespace illum::viewer
