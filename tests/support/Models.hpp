#pragma once
#include "scene/Scene.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace illum::test {

std::filesystem::path testData(const std::string& relative);  // under tests/data (see its README)
std::filesystem::path sample(const std::string& name);        // under samples/

// The optional glTF corpus of the sweeps (-DILLUM_ASSETS, a folder with gltf/ and broken/): empty
// when the build has none. A test that needs it skips with kNoCorpus:
//   if (corpus().empty()) GTEST_SKIP() << kNoCorpus;
std::filesystem::path corpus();
extern const char* const kNoCorpus;

// Every .gltf and .glb under the corpus's gltf/, sorted; none without a corpus.
std::vector<std::filesystem::path> allModels();

// Adds a point light (above and in front, range from the cutoff) and a dim directional light scaled
// to the scene's bounds, for models that carry no lights of their own.
void addTestLights(Scene& scene);

}  // namespace illum::test
