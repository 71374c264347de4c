#include "support/Models.hpp"

#include "support/Scenes.hpp"

#include <algorithm>
#include <glm/geometric.hpp>

namespace illum::test {

std::filesystem::path testData(const std::string& relative) {
  return std::filesystem::path(ILLUM_TEST_DATA) / relative;
}
std::filesystem::path sample(const std::string& name) {
  return std::filesystem::path(ILLUM_SOURCE_DIR) / "samples" / name;
}
std::filesystem::path corpus() { return std::filesystem::path(ILLUM_ASSETS); }

const char* const kNoCorpus =
    "no glTF corpus: this sweep runs over a folder of models and broken files (gltf/, broken/) given to the "
    "build as -DILLUM_ASSETS=/path/to/assets (by default ../shared/assets, where it exists)";

std::vector<std::filesystem::path> allModels() {
  std::vector<std::filesystem::path> out;
  // Called while tests are registered (and listed at build time): without a corpus, list none
  // rather than abort; the sweep then skips with kNoCorpus.
  std::error_code ec;
  if (corpus().empty() || !std::filesystem::is_directory(corpus() / "gltf", ec)) return out;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(corpus() / "gltf")) {
    const auto ext = entry.path().extension();
    if (ext == ".gltf" || ext == ".glb") out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void addTestLights(Scene& scene) {
  const Bounds b = scene.bounds();
  const glm::vec3 c = b.valid() ? b.center() : glm::vec3(0.0f);
  const float r = b.valid() ? std::max(b.radius(), 1e-3f) : 1.0f;
  PointLight p = pointLight(c + r * glm::vec3(0.6f, 0.9f, 1.2f), 3.0f * r * r);
  p.color = {1.0f, 0.95f, 0.85f};
  scene.lights.push_back({"test point", p});
  scene.lights.push_back(
      {"test directional", directionalLight(glm::normalize(glm::vec3(-0.4f, -0.7f, -0.5f)), 0.4f)});
}

}  // namespace illum::test
