#include "scene/DefaultLight.hpp"

#include <glm/geometric.hpp>

namespace illum {

bool addDefaultLight(Scene& scene) {
  if (!scene.defaultLight || !scene.lights.empty() || !scene.generators.empty() ||
      scene.animation.sun)
    return false;
  DirectionalLight light;
  light.direction = glm::normalize(glm::vec3(1.0f, -1.0f, -2.0f));
  light.fixedToCamera = true;
  scene.lights.push_back({kDefaultLightName, light});
  scene.fixedLights = scene.lights.size();
  return true;
}

}  // namespace illum
