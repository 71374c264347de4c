#include "scene/PrimitiveBuilder.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <limits>

namespace illum {
namespace {

PrimitiveInput quad() {
  PrimitiveInput in;
  in.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  return in;
}

TEST(PrimitiveBuilderTest, StripsKeepTheFirstTrianglesWinding) {
  EXPECT_EQ(triangulate({0, 1, 2, 3}, 5), (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3}));
  EXPECT_EQ(triangulate({0, 1, 2, 3}, 6), (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(triangulate({0, 1, 2, 3}, 4),
            (std::vector<std::uint32_t>{0, 1, 2}));  // trailing partial dropped
}

TEST(PrimitiveBuilderTest, MissingNormalsBecomeFlatFaceNormals) {
  PrimitiveInput in = quad();
  in.mode = 5;
  Primitive out;
  BuildReport report;
  ASSERT_TRUE(buildPrimitive(in, out, report));
  ASSERT_EQ(out.triangleCount(), 2u);
  EXPECT_EQ(out.vertices.size(), 6u);  // one vertex per corner
  for (const auto& v : out.vertices)
    EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));  // both strip triangles face +z
}

TEST(PrimitiveBuilderTest, BrokenTrianglesAreDroppedAndCounted) {
  PrimitiveInput in = quad();
  in.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  in.indices = {0, 1, 2, 2, 1, 99};  // second triangle has an index past the 4 vertices
  Primitive out;
  BuildReport report;
  ASSERT_TRUE(buildPrimitive(in, out, report));
  EXPECT_EQ(out.triangleCount(), 1u);
  EXPECT_EQ(report.droppedTriangles, 1u);
  in.indices = {0, 1, 2};
  in.positions[0] = std::numeric_limits<float>::infinity();
  buildPrimitive(in, out, report);
  EXPECT_EQ(out.triangleCount(), 0u);
  EXPECT_EQ(report.droppedTriangles, 2u);
}

TEST(PrimitiveBuilderTest, UnusableNormalsAreRepairedNotLeftToNaN) {
  PrimitiveInput in = quad();
  in.normals = {0, 0, 0, 0, 0, 0.1f, NAN, 0, 0, 0, 0, 5};
  in.indices = {0, 1, 2, 2, 1, 3};
  Primitive out;
  BuildReport report;
  ASSERT_TRUE(buildPrimitive(in, out, report));
  EXPECT_EQ(report.repairedNormals, 2u);
  for (const auto& v : out.vertices) {
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
    EXPECT_NEAR(v.normal.z, 1.0f, 1e-6f);
  }
}

TEST(PrimitiveBuilderTest, LinesAndPointsAreNotBuilt) {
  PrimitiveInput in = quad();
  Primitive out;
  BuildReport report;
  for (int mode : {0, 1, 2, 3}) {
    in.mode = mode;
    EXPECT_FALSE(buildPrimitive(in, out, report));
  }
}

}  // namespace
}  // namespace illum
