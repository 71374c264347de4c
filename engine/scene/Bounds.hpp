#pragma once
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <limits>

namespace illum {

// An axis-aligned box; non-finite points are ignored so one bad vertex cannot make the scene
// infinite.
struct Bounds {
  glm::vec3 min{std::numeric_limits<float>::max()};
  glm::vec3 max{std::numeric_limits<float>::lowest()};

  bool valid() const { return min.x <= max.x && min.y <= max.y && min.z <= max.z; }
  void add(const glm::vec3& p) {
    if (!glm::all(glm::lessThan(glm::abs(p), glm::vec3(std::numeric_limits<float>::max())))) return;
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  void add(const Bounds& b) {
    if (b.valid()) add(b.min), add(b.max);
  }
  Bounds transformed(const glm::mat4& m) const {
    Bounds out;
    if (!valid()) return out;
    for (int i = 0; i < 8; ++i)
      out.add(glm::vec3(m * glm::vec4(i & 1 ? max.x : min.x, i & 2 ? max.y : min.y,
                                      i & 4 ? max.z : min.z, 1.0f)));
    return out;
  }
  glm::vec3 center() const { return (min + max) * 0.5f; }
  float radius() const { return glm::length(max - min) * 0.5f; }
};

}  // namespace illum
