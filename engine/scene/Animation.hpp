#pragma once
#include "scene/Sun.hpp"

#include <glm/vec3.hpp>
#include <optional>
#include <vector>

namespace illum {

struct Scene;

// A generated light circling a centre in the horizontal plane.
struct LightOrbit {
  int light = 0;  // index into Scene::lights
  glm::vec3 centre{0.0f};
  float radius = 1.0f;
  float period = 10.0f;  // seconds per turn; negative turns the other way
  float phase = 0.0f;    // radians
};

// What changes with time: orbiting lights and the sun (a directional light in Scene::lights).
struct Animation {
  std::vector<LightOrbit> orbits;
  std::optional<Sun> sun;
  int sunLight = -1;
};

// Moves the scene to time `seconds`: light positions, the sun's light, the ambient and the sky.
void animate(Scene& scene, float seconds);

}  // namespace illum
