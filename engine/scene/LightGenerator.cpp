#include "scene/LightGenerator.hpp"

#include "scene/Scene.hpp"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <random>

namespace illum {

namespace {

// A hue on the colour wheel at full saturation, as linear RGB in [0, 1].
glm::vec3 hue(float h) {
  const glm::vec3 k = glm::mod(glm::vec3(5.0f, 3.0f, 1.0f) + h * 6.0f, 6.0f);
  return glm::vec3(1.0f) - glm::clamp(glm::min(k, 4.0f - k), 0.0f, 1.0f);
}

}  // namespace

long LightGenerator::scaledCount(float countScale) const {
  return std::max(1L, std::lround(count * (grid ? std::sqrt(countScale) : countScale)));
}

std::uint64_t LightGenerator::lightCount(float countScale) const {
  const auto n = static_cast<std::uint64_t>(scaledCount(countScale));
  return grid ? n * n : n;
}

void generateLights(Scene& scene, const LightGenerator& g, float countScale) {
  std::mt19937 rng(g.seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<glm::vec3> positions;
  if (g.grid) {
    const int n = static_cast<int>(g.scaledCount(countScale));
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < n; ++k) {
        const glm::vec3 t((i + 0.5f) / n, 0.5f, (k + 0.5f) / n);
        positions.push_back(glm::mix(g.min, g.max, t));
      }
  } else {
    for (std::uint64_t i = 0; i < g.lightCount(countScale); ++i)
      positions.push_back(glm::mix(g.min, g.max, glm::vec3(u(rng), u(rng), u(rng))));
  }
  for (const glm::vec3& p : positions) {
    const glm::vec3 tint =
        glm::mix(g.color, hue(u(rng)) * glm::vec3(std::max({g.color.r, g.color.g, g.color.b})),
                 g.colorSpread);
    LocalLight base;
    base.position = p;
    base.color = tint;
    base.intensity = g.intensity;
    base.range = g.range;
    Light light;
    if (g.type == LIGHT_SPOT) {
      SpotLight s;
      static_cast<LocalLight&>(s) = base;
      s.direction = {0.0f, -1.0f, 0.0f};
      s.innerCone = g.spotInner;
      s.outerCone = g.spotOuter;
      light = {"generated spot", s};
    } else {
      PointLight pt;
      static_cast<LocalLight&>(pt) = base;
      light = {"generated point", pt};
    }
    if (g.orbitRadius && g.orbitPeriod)
      scene.animation.orbits.push_back({static_cast<int>(scene.lights.size()), p, *g.orbitRadius,
                                        *g.orbitPeriod * (u(rng) < 0.5f ? -1.0f : 1.0f),
                                        6.2831853f * u(rng)});
    scene.lights.push_back(std::move(light));
  }
}

}  // namespace illum
