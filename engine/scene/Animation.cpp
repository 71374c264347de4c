#include "scene/Animation.hpp"

#include "scene/Scene.hpp"

#include <cmath>
#include <numbers>

namespace illum {

void animate(Scene& scene, float seconds) {
  for (const auto& orbit : scene.animation.orbits) {
    auto* local = std::get_if<PointLight>(&scene.lights[orbit.light].kind);
    LocalLight* light = local ? static_cast<LocalLight*>(local)
                              : std::get_if<SpotLight>(&scene.lights[orbit.light].kind);
    const float angle = orbit.phase + 2.0f * std::numbers::pi_v<float> * seconds / orbit.period;
    light->position =
        orbit.centre + orbit.radius * glm::vec3(std::cos(angle), 0.0f, std::sin(angle));
  }
  if (scene.animation.sun && scene.animation.sunLight >= 0) {
    const Sun::State s = scene.animation.sun->at(seconds);
    auto& light = std::get<DirectionalLight>(scene.lights[scene.animation.sunLight].kind);
    light.direction = s.direction;
    light.color = s.color;
    light.intensity = 1.0f;
    scene.ambient = s.ambient;
    scene.background = s.sky;
  }
}

}  // namespace illum
