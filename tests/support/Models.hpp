#pragma once
#include "scene/Scene.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace illum::test {

std::filesystem::path asset(const std::string& relative);  // under ../shared/assets
std::filesystem::path sample(const std::string& name);     // under samples/

// Every .gltf and .glb under shared/assets/gltf, sorted.
std::vector<std::filesystem::path> allModels();

// Adds a point light (above and in front, range from the cutoff) and a dim directional light scaled to
// the scene's bounds, for models that carry no lights of their own.
void addTestLights(Scene& scene);

}  // namespace illum::test
