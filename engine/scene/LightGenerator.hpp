#pragma once
#include "scene/Light.hpp"

#include <cstdint>
#include <optional>

namespace illum {

struct Scene;

// A scene file's light generator: N point or spot lights on a grid or at seeded random places in a
// box, colours spread around a base colour, optionally orbiting where they were placed.
struct LightGenerator {
  bool grid = false;
  int count = 16;          // random: the number of lights; grid: lights per side (x and z)
  int type = LIGHT_POINT;  // LIGHT_POINT or LIGHT_SPOT (spots point straight down)
  unsigned seed = 1;
  glm::vec3 min{-1.0f}, max{1.0f};
  std::optional<float> range;
  float intensity = 1.0f;
  glm::vec3 color{1.0f};
  float colorSpread = 0.0f;  // 0: all `color`; 1: fully random hues
  float spotOuter = 0.6f, spotInner = 0.4f;
  std::optional<float> orbitRadius, orbitPeriod;

  // The lights it makes at `countScale`: count, or count x count on a grid (each side scaled by the
  // root).
  std::uint64_t lightCount(float countScale = 1.0f) const;
  // The `count` that makes the lights of `countScale` x this one's (per side, for a grid).
  long scaledCount(float countScale) const;
};

// Appends the generator's lights (and their orbits) to `scene`. `countScale` multiplies the number
// of lights (the viewer's L and Shift+L); a grid keeps its shape and scales each side by its square
// root.
void generateLights(Scene& scene, const LightGenerator& generator, float countScale = 1.0f);

}  // namespace illum
