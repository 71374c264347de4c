#include "scene/Shapes.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace illum {
namespace {

// Every triangle is counter-clockwise seen from outside and its corner normals agree with its face.
void expectOutward(const Primitive& p, const char* name) {
  for (std::size_t t = 0; t < p.indices.size(); t += 3) {
    const Vertex &a = p.vertices[p.indices[t]], &b = p.vertices[p.indices[t + 1]],
                 &c = p.vertices[p.indices[t + 2]];
    const glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
    ASSERT_GT(glm::dot(face, a.normal + b.normal + c.normal), 0.0f)
        << name << " triangle " << t / 3;
  }
}

TEST(ShapesTest, SpheresBoxesAndPlanesFaceOutward) {
  const Primitive sphere = makeSphere(8, 16, 0), box = makeBox(0), plane = makePlane(3, 0);
  expectOutward(sphere, "sphere");
  expectOutward(box, "box");
  expectOutward(plane, "plane");
  EXPECT_EQ(sphere.triangleCount(), 8u * 16u * 2u - 2u * 16u);  // no zero-area pole triangles
  EXPECT_EQ(box.triangleCount(), 12u);
  EXPECT_EQ(plane.triangleCount(), 18u);
  for (const auto& v : sphere.vertices) EXPECT_NEAR(glm::length(v.position), 1.0f, 1e-6f);
  for (const auto& v : box.vertices) EXPECT_NEAR(glm::dot(v.position, v.normal), 1.0f, 1e-6f);
}

}  // namespace
}  // namespace illum
