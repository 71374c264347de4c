#include "scene/SceneLimits.hpp"

#include "scene/Scene.hpp"
#include "util/Errors.hpp"

namespace illum {

void SceneBudget::charge(std::uint64_t& total, std::uint64_t amount, std::uint64_t limit,
                         const std::string& what) {
  if (amount > limit || total > limit - amount)
    throw Error(what + ": " + std::to_string(amount) + " more would pass the limit of " +
                std::to_string(limit) + " for the whole scene");
  total += amount;
}

void checkSceneCost(const Scene& scene) {
  std::uint64_t instances = 0, lights = 0, drawn = 0;
  SceneBudget::charge(instances, scene.instances.size(), limits::kInstances,
                      scene.source + ": mesh instances");
  SceneBudget::charge(lights, scene.lights.size(), limits::kLights, scene.source + ": lights");
  for (const auto& instance : scene.instances)
    for (const auto& p : scene.meshes[static_cast<std::size_t>(instance.mesh)].primitives)
      SceneBudget::charge(drawn, p.triangleCount(), limits::kDrawnTriangles,
                          scene.source + ": triangles drawn a frame (all instances)");
}

}  // namespace illum
