#pragma once
#include "scene/Scene.hpp"
#include "scene/SceneLimits.hpp"

#include <filesystem>

namespace illum {

struct LoadOptions {
  bool confine = true;  // a scene file names its glTF files by relative paths, not absolute ones
  bool pixels = true;   // decode the images materials read (`illum info` needs only their headers)
};
// One scene load: what it may read, what it has cost so far, and the files it has read.
struct SceneLoad {
  LoadOptions options;
  SceneBudget budget;
  std::vector<std::filesystem::path> inputs;
};

// Loads a glTF 2.0 file (.gltf or .glb) with its KHR_lights_punctual lights and first perspective
// camera. Throws Error naming the file and the fault for anything malformed, unsupported or over
// the limits of SceneLimits.hpp; logs warnings for what it skips (line and point primitives,
// unknown light types).
Scene loadGltf(const std::filesystem::path& file, const LoadOptions& options = {});
// As part of a larger load (a scene file's objects), charging its budget.
Scene loadGltf(const std::filesystem::path& file, SceneLoad& load);

}  // namespace illum
