#pragma once
#include "scene/Scene.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

namespace illum::viewer {

// Ctrl+S: the scene as the viewer shows it, as a scene file that loads back to the same camera and
// lights. Its objects are the source's (a glTF source is its one object), placed without their own
// lights; `lights` lists every light as it is now, the generators as the source wrote them (their
// counts x `lightScale`); the sun, ambient and materials stay as the source has them; `time` is
// the clock. Not written: the default light (it comes back by itself) and the sun's light.
nlohmann::json savedScene(const Scene& scene, const Camera& camera, float time, float lightScale);

// Writes savedScene next to the scene's source, as SOURCE.view-NNN.scene.json with the first NNN
// whose file does not exist (so it loads with the source's files without --unconfined); returns
// the file. Throws Error naming it when it cannot be written.
std::filesystem::path saveScene(const Scene& scene, const Camera& camera, float time,
                                float lightScale);

}  // namespace illum::viewer
