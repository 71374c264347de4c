#include "scene/Tangents.hpp"

#include <cmath>
#include <glm/geometric.hpp>

namespace illum {

namespace {

// Any unit vector orthogonal to a unit n.
glm::vec3 orthogonal(const glm::vec3& n) {
  const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  const glm::vec3 t = glm::cross(axis, n);
  return glm::dot(t, t) > 1e-20f ? glm::normalize(t) : axis;  // n may be 0 (a degenerate face)
}

}  // namespace

void generateTangents(Primitive& p, int uvSet) {
  const std::size_t n = p.vertices.size();
  const auto uv = [&](std::uint32_t i) {
    return uvSet == 1 ? p.texcoords1[i] : p.vertices[i].texcoord;
  };
  std::vector<glm::vec3> along(n, glm::vec3(0.0f)), up(n, glm::vec3(0.0f));  // +u and +v
  for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
    const std::uint32_t ia = p.indices[t], ib = p.indices[t + 1], ic = p.indices[t + 2];
    const glm::vec3 e1 = p.vertices[ib].position - p.vertices[ia].position,
                    e2 = p.vertices[ic].position - p.vertices[ia].position;
    const glm::vec2 d1 = uv(ib) - uv(ia), d2 = uv(ic) - uv(ia);
    const float area = d1.x * d2.y - d2.x * d1.y;  // signed, twice the UV area
    if (!(std::abs(area) > 1e-20f)) continue;
    // Solving e = du·T + dv·B for the triangle, scaled by the UV area (so larger triangles weigh
    // more and the division cannot blow up).
    const glm::vec3 tu = (e1 * d2.y - e2 * d1.y) * std::copysign(1.0f, area);
    const glm::vec3 tv = (e2 * d1.x - e1 * d2.x) * std::copysign(1.0f, area);
    for (int k = 0; k < 3; ++k) along[p.indices[t + k]] += tu, up[p.indices[t + k]] += tv;
  }
  p.tangents.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3 normal = p.vertices[i].normal;
    glm::vec3 t = along[i] - glm::dot(normal, along[i]) * normal;
    const float length = glm::length(t);
    t = length > 1e-20f && std::isfinite(length) ? t / length : orthogonal(normal);
    // The map's +Y runs along decreasing v.
    const float w = glm::dot(glm::cross(normal, t), -up[i]) < 0.0f ? -1.0f : 1.0f;
    p.tangents[i] = glm::vec4(t, w);
  }
}

}  // namespace illum
