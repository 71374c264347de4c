#include "gpu/VolumeMeshes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace illum {

VolumeMesh unitSphereVolume(int subdivisions) {
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  std::vector<glm::vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                              {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                              {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  const int faces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                            {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                            {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                            {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  std::vector<glm::vec3> tris;
  for (const auto& f : faces)
    for (int k : f) tris.push_back(glm::normalize(v[k]));
  for (int s = 0; s < subdivisions; ++s) {
    std::vector<glm::vec3> next;
    for (std::size_t i = 0; i < tris.size(); i += 3) {
      const glm::vec3 a = tris[i], b = tris[i + 1], c = tris[i + 2];
      const glm::vec3 ab = glm::normalize(a + b), bc = glm::normalize(b + c),
                      ca = glm::normalize(c + a);
      next.insert(next.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
    }
    tris = std::move(next);
  }
  // Vertices sit on the sphere, so faces cut inside it; push them out by the smallest face
  // distance.
  float inradius = 1.0f;
  for (std::size_t i = 0; i < tris.size(); i += 3) {
    const glm::vec3 n = glm::normalize(glm::cross(tris[i + 1] - tris[i], tris[i + 2] - tris[i]));
    inradius = std::min(inradius, std::abs(glm::dot(n, tris[i])));
  }
  for (auto& p : tris) p /= inradius;
  return {tris};
}

VolumeMesh unitConeVolume(int segments) {
  // The base polygon's edges touch the unit circle when its corners are at 1/cos(pi/segments).
  const float r = 1.0f / std::cos(std::numbers::pi_v<float> / static_cast<float>(segments));
  std::vector<glm::vec3> tris;
  const glm::vec3 apex(0.0f), centre(0.0f, 0.0f, 1.0f);
  for (int i = 0; i < segments; ++i) {
    const float a0 =
        2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(segments);
    const float a1 =
        2.0f * std::numbers::pi_v<float> * static_cast<float>(i + 1) / static_cast<float>(segments);
    const glm::vec3 p0(r * std::cos(a0), r * std::sin(a0), 1.0f),
        p1(r * std::cos(a1), r * std::sin(a1), 1.0f);
    tris.insert(tris.end(), {apex, p1, p0});    // side, facing outward
    tris.insert(tris.end(), {centre, p0, p1});  // base cap, facing +z
  }
  return {tris};
}

GpuVolume::GpuVolume(const VolumeMesh& mesh) {
  vertices_.upload(std::span<const glm::vec3>(mesh.vertices));
  count_ = static_cast<GLsizei>(mesh.vertices.size());
  GLuint vao = 0;
  glCreateVertexArrays(1, &vao);
  vao_ = gl::VertexArrayHandle(vao);
  glVertexArrayVertexBuffer(vao, 0, vertices_.id(), 0, sizeof(glm::vec3));
  glEnableVertexArrayAttrib(vao, 0);
  glVertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(vao, 0, 0);
}

void GpuVolume::drawInstanced(int instances) const {
  if (instances <= 0) return;
  glBindVertexArray(vao_.id());
  glDrawArraysInstanced(GL_TRIANGLES, 0, count_, instances);
}

}  // namespace illum
