#include "scene/Light.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace illum {

namespace {
// In double: far from the origin the world position and the view translation are both large, and
// only their difference, small, goes to the GPU.
glm::vec3 toView(const glm::dmat4& view, const glm::vec3& p) {
  return glm::vec3(view * glm::dvec4(glm::dvec3(p), 1.0));
}
glm::vec3 directionToView(const glm::dmat4& view, const glm::vec3& d) {
  const glm::dvec3 v = glm::dvec3(view * glm::dvec4(glm::dvec3(d), 0.0));
  return glm::vec3(v / std::sqrt(std::max(glm::dot(v, v), 1e-24)));
}
}  // namespace

void Light::place(const glm::mat4& world) {
  const glm::vec3 axis(world * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f));
  const glm::vec3 direction =
      glm::length(axis) > 0.0f ? glm::normalize(axis) : glm::vec3(0.0f, 0.0f, -1.0f);
  std::visit(
      [&](auto& l) {
        if constexpr (requires { l.position; }) l.position = glm::vec3(world[3]);
        if constexpr (requires { l.direction; }) l.direction = direction;
      },
      kind);
}

float LightColor::peak() const { return intensity * std::max({color.r, color.g, color.b}); }

float LocalLight::effectiveRange(float cutoff) const {
  if (range) return *range;
  // The distance where intensity x max(colour) / d^2 falls to the cutoff threshold, in double and
  // kept finite: an intensity of 2e36 or a denormal cutoff would overflow single precision.
  const double reach = std::sqrt(std::max(static_cast<double>(peak()), 0.0) / cutoff);
  return static_cast<float>(std::min(reach, 1e30));
}

gpu::GpuLight PointLight::pack(const glm::dmat4& view, float cutoff) const {
  return {glm::vec4(toView(view, position), effectiveRange(cutoff)),
          glm::vec4(0, 0, -1, LIGHT_POINT), glm::vec4(color * intensity, 0.0f), glm::vec4(0.0f)};
}

float SpotLight::coneScale() const {
  return 1.0f / std::max(1e-3f, std::cos(innerCone) - std::cos(outerCone));
}
float SpotLight::coneOffset() const { return -std::cos(outerCone) * coneScale(); }

gpu::GpuLight SpotLight::pack(const glm::dmat4& view, float cutoff) const {
  return {glm::vec4(toView(view, position), effectiveRange(cutoff)),
          glm::vec4(directionToView(view, direction), LIGHT_SPOT),
          glm::vec4(color * intensity, 0.0f),
          glm::vec4(coneScale(), coneOffset(), exponent, std::tan(outerCone))};
}

gpu::GpuLight DirectionalLight::pack(const glm::dmat4& view, float) const {
  const glm::vec3 d = fixedToCamera ? direction : directionToView(view, direction);
  return {glm::vec4(0.0f), glm::vec4(d, LIGHT_DIRECTIONAL), glm::vec4(color * intensity, 0.0f),
          glm::vec4(0.0f)};
}

int Light::type() const {
  if (std::holds_alternative<PointLight>(kind)) return LIGHT_POINT;
  if (std::holds_alternative<SpotLight>(kind)) return LIGHT_SPOT;
  return LIGHT_DIRECTIONAL;
}

}  // namespace illum
