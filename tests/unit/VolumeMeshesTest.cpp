// Light volumes must enclose what the light reaches, or light is cut off at the volume's faces.
#include "gpu/VolumeMeshes.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <glm/geometric.hpp>
#include <random>

namespace illum {
namespace {

struct Plane {
  glm::vec3 n;
  float d;  // n·x <= d inside
};

std::vector<Plane> faces(const VolumeMesh& mesh) {
  std::vector<Plane> out;
  for (std::size_t i = 0; i < mesh.vertices.size(); i += 3) {
    const glm::vec3 a = mesh.vertices[i], b = mesh.vertices[i + 1], c = mesh.vertices[i + 2];
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    out.push_back({n, glm::dot(n, a)});
  }
  return out;
}

bool inside(const std::vector<Plane>& planes, const glm::vec3& p, float slack) {
  for (const auto& f : planes)
    if (glm::dot(f.n, p) > f.d + slack) return false;
  return true;
}

TEST(VolumeMeshesTest, SphereVolumeEnclosesTheUnitSphereTightly) {
  const VolumeMesh mesh = unitSphereVolume(kLightSphereSubdivisions);
  EXPECT_EQ(mesh.vertices.size(), 20u * 3u * (1u << (2 * kLightSphereSubdivisions)));
  const auto planes = faces(mesh);
  for (const auto& f : planes) EXPECT_GT(f.d, 0.0f) << "a face points inward";
  std::mt19937 rng(7);
  std::normal_distribution<float> g;
  for (int i = 0; i < 2000; ++i) {
    const glm::vec3 p = glm::normalize(glm::vec3(g(rng), g(rng), g(rng)));
    ASSERT_TRUE(inside(planes, p, 1e-5f)) << p.x << "," << p.y << "," << p.z;
  }
  // no more than 10% overdraw radius
  for (const auto& v : mesh.vertices) EXPECT_LT(glm::length(v), 1.1f);
}

TEST(VolumeMeshesTest, ConeVolumeEnclosesTheSpotsSphericalSector) {
  const VolumeMesh unit = unitConeVolume(kLightConeSegments);
  for (const float outer : {0.1f, 0.6f, 1.2f}) {
    // light_volume.vert: x, y scaled by tan(outer), z along the axis, all by the range (1 here).
    VolumeMesh mesh = unit;
    for (auto& v : mesh.vertices) v = glm::vec3(v.x * std::tan(outer), v.y * std::tan(outer), v.z);
    const auto planes = faces(mesh);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int i = 0; i < 2000; ++i) {
      const float theta = outer * std::sqrt(u(rng)), phi = 6.2831853f * u(rng),
                  d = std::cbrt(u(rng));
      const glm::vec3 p = d * glm::vec3(std::sin(theta) * std::cos(phi),
                                        std::sin(theta) * std::sin(phi), std::cos(theta));
      ASSERT_TRUE(inside(planes, p, 1e-5f))
          << "outer " << outer << " d " << d << " theta " << theta;
    }
  }
}

}  // namespace
}  // namespace illum
