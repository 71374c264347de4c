#include "scene/Material.hpp"

#include <gtest/gtest.h>
#include <cmath>

namespace illum {
namespace {

TEST(MaterialTest, ShininessFromRoughnessFollowsLightingMd) {
  EXPECT_FLOAT_EQ(shininessFromRoughness(1.0f), 1.0f);      // 2/1 - 2 = 0, clamped to 1
  EXPECT_FLOAT_EQ(shininessFromRoughness(0.5f), 30.0f);     // alpha = 0.25: 2/0.0625 - 2
  EXPECT_FLOAT_EQ(shininessFromRoughness(0.0f), 10000.0f);  // r clamped to 0.03: 2/0.03^4 - 2 > 1e4
  EXPECT_FLOAT_EQ(shininessFromRoughness(-5.0f), 10000.0f);
  EXPECT_FLOAT_EQ(shininessFromRoughness(std::nanf("")), 1.0f);  // NaN roughness treated as 1
}

TEST(MaterialTest, OverridesAreClampedAndPreferred) {
  Material m;
  m.roughness = 0.5f;
  EXPECT_FLOAT_EQ(m.specularExponent(), 30.0f);
  m.shininess = 0.0f;
  EXPECT_FLOAT_EQ(m.specularExponent(), 1.0f);
  m.shininess = -3.0f;
  EXPECT_FLOAT_EQ(m.specularExponent(), 1.0f);
  m.shininess = 1e6f;
  EXPECT_FLOAT_EQ(m.specularExponent(), 10000.0f);
  m.baseColor = {0.2f, 0.4f, 0.6f, 1.0f};
  EXPECT_EQ(m.diffuseFactor(), glm::vec3(0.2f, 0.4f, 0.6f));
  m.kd = glm::vec3(0.9f);
  EXPECT_EQ(m.diffuseFactor(), glm::vec3(0.9f));
  // glTF's BRDF, as the file's author saw it, unless a model is named
  EXPECT_EQ(m.shadingModel(), ShadingModel::Pbr);
}

TEST(MaterialTest, ModelNames) {
  EXPECT_EQ(parseShadingModel("blinn-phong"), ShadingModel::BlinnPhong);
  EXPECT_EQ(parseShadingModel("toon"), ShadingModel::Toon);
  EXPECT_FALSE(parseShadingModel("lambert"));
  EXPECT_STREQ(toString(ShadingModel::BlinnPhong), "blinn-phong");
}

}  // namespace
}  // namespace illum
