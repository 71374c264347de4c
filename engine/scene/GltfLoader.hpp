#pragma once
#include "scene/Scene.hpp"

#include <filesystem>

namespace illum {

// Loads a glTF 2.0 file (.gltf or .glb) with its KHR_lights_punctual lights and first perspective camera.
// Throws Error naming the file and the fault for anything malformed or unsupported; logs warnings for
// what it skips (line and point primitives, unknown light types, unusable textures).
Scene loadGltf(const std::filesystem::path& file);

}  // namespace illum
