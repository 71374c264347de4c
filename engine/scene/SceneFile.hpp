#pragma once
#include "scene/GltfLoader.hpp"
#include "scene/Scene.hpp"

#include <filesystem>

namespace illum {

// Loads a scene: a glTF file (.gltf, .glb) or a scene file (.scene.json, documented in
// docs/scene-files.md) that composes glTF files, shapes, lights, light generators, the sun, the
// ambient and the camera.
Scene loadScene(const std::filesystem::path& file, const LoadOptions& options = {});
Scene loadSceneFile(const std::filesystem::path& file, const LoadOptions& options = {});

// Drops the generated lights and generates them again with `countScale` (the viewer's L and
// Shift+L); an Error, before anything changes, if that would make more than limits::kLights lights.
void regenerateLights(Scene& scene, float countScale);

}  // namespace illum
