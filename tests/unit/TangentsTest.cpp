#include "scene/Tangents.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace illum::test {
namespace {

// A unit quad in the xy plane facing +z, with `uv(x, y)` at its corners.
template <typename Uv>
Primitive quad(Uv uv) {
  Primitive p;
  const glm::vec3 n(0, 0, 1);
  for (const glm::vec2 xy : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(1, 1), glm::vec2(0, 1)})
    p.vertices.push_back({glm::vec3(xy, 0.0f), n, uv(xy)});
  p.indices = {0, 1, 2, 0, 2, 3};
  p.hasTexcoords = true;
  return p;
}

void expectTangents(const Primitive& p, glm::vec3 t, float w) {
  ASSERT_EQ(p.tangents.size(), p.vertices.size());
  for (const glm::vec4& tangent : p.tangents) {
    EXPECT_NEAR(glm::distance(glm::vec3(tangent), t), 0.0f, 1e-6f);
    EXPECT_EQ(tangent.w, w);
  }
}

// t runs along increasing u; cross(n, t) w along decreasing v, the normal map's +Y (glTF's v runs
// down the image).
TEST(TangentsTest, FollowIncreasingUAndTheMapsUpAlongDecreasingV) {
  Primitive p = quad([](glm::vec2 xy) { return glm::vec2(xy.x, 1.0f - xy.y); });  // v down
  generateTangents(p);
  expectTangents(p, {1, 0, 0}, 1.0f);         // cross(+z, +x) = +y: up the quad, where v decreases
  p = quad([](glm::vec2 xy) { return xy; });  // v up: the map's +Y points down the quad
  generateTangents(p);
  expectTangents(p, {1, 0, 0}, -1.0f);
  p = quad([](glm::vec2 xy) { return glm::vec2(1.0f - xy.x, 1.0f - xy.y); });  // u mirrored
  generateTangents(p);
  expectTangents(p, {-1, 0, 0}, -1.0f);
}

TEST(TangentsTest, DegenerateUvsGiveAFiniteTangentOrthogonalToTheNormal) {
  Primitive p = quad([](glm::vec2) { return glm::vec2(0.5f); });
  generateTangents(p);
  ASSERT_EQ(p.tangents.size(), 4u);
  for (const glm::vec4& t : p.tangents) {
    EXPECT_NEAR(glm::length(glm::vec3(t)), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(glm::vec3(t), glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
  }
}

}  // namespace
}  // namespace illum::test
