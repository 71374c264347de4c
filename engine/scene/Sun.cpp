#include "scene/Sun.hpp"

#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <numbers>

namespace illum {

namespace {
float smoothstep(float e0, float e1, float x) {
  const float t = glm::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}
}  // namespace

Sun::State Sun::at(float seconds) const {
  const float angle = 2.0f * std::numbers::pi_v<float> * seconds / period;
  // Rodrigues' rotation of `sunrise` about `axis` (perpendicular to it): the sun's path is a great
  // circle.
  const glm::vec3 a = glm::normalize(axis), s = glm::normalize(sunrise - glm::dot(sunrise, a) * a);
  const glm::vec3 toSun = std::cos(angle) * s + std::sin(angle) * glm::cross(s, a);
  // rounding can overshoot 1, and asin(1.0000001) is NaN
  const float elevation = glm::clamp(toSun.y, -1.0f, 1.0f);
  // White at height, orange-red near the horizon, fading to nothing at it.
  const glm::vec3 warm(1.0f, 0.42f, 0.18f), noon(1.0f, 0.96f, 0.9f);
  const glm::vec3 color = glm::mix(warm, noon, smoothstep(0.0f, 0.4f, elevation)) * intensity *
                          smoothstep(0.0f, 0.08f, elevation);
  const float day = smoothstep(-0.15f, 0.25f, elevation);
  const glm::vec3 night(0.005f, 0.007f, 0.02f), dusk(0.45f, 0.22f, 0.12f),
      blue(0.25f, 0.45f, 0.85f);
  const glm::vec3 sky = glm::mix(glm::mix(night, dusk, smoothstep(-0.15f, 0.0f, elevation)), blue,
                                 smoothstep(0.0f, 0.3f, elevation));
  return {toSun,
          -toSun,
          elevation > 0.0f ? color : glm::vec3(0.0f),
          elevation,
          glm::mix(nightAmbient, dayAmbient, day),
          sky};
}

}  // namespace illum
