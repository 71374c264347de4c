#include "scene/SceneFile.hpp"
#include "scene/Sun.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace illum {
namespace {

void expectNear(const glm::vec3& a, const glm::vec3& b) {
  EXPECT_NEAR(glm::length(a - b), 0.0f, 1e-5f) << a.x << "," << a.y << "," << a.z;
}

TEST(SunTest, RisesCulminatesAndSetsOverOnePeriod) {
  Sun sun;
  sun.period = 40.0f;
  expectNear(sun.at(0.0f).toSun, sun.sunrise);  // on the horizon at t = 0
  expectNear(sun.at(10.0f).toSun,
             glm::vec3(0.0f, 1.0f, 0.0f));              // at the zenith a quarter period later
  expectNear(sun.at(20.0f).toSun, -sun.sunrise);        // setting opposite at half the period
  expectNear(sun.at(40.0f).toSun, sun.at(0.0f).toSun);  // and round again
  expectNear(sun.at(10.0f).direction, glm::vec3(0.0f, -1.0f, 0.0f));  // it shines down at noon
}

TEST(SunTest, NoDirectLightBelowTheHorizonAndWarmNearIt) {
  Sun sun;
  for (const float t : {12.5f, 18.0f, 23.9f}) {  // the second half of the day: below the horizon
    EXPECT_LT(sun.at(t).elevation, 0.0f);
    EXPECT_EQ(sun.at(t).color, glm::vec3(0.0f)) << t;
  }
  const auto noon = sun.at(6.0f), low = sun.at(0.5f);
  EXPECT_GT(noon.color.b / noon.color.r, 0.8f);
  EXPECT_LT(low.color.b / low.color.r, 0.5f);                  // warm near the horizon
  EXPECT_GT(glm::length(noon.color), glm::length(low.color));  // and brighter high up
  EXPECT_GT(noon.ambient.b, sun.at(18.0f).ambient.b);          // night ambient is darker
  EXPECT_GT(noon.sky.b, sun.at(18.0f).sky.b);
}

TEST(SunTest, AnimateMovesTheSunLightAndOrbits) {
  Scene scene;
  scene.animation.sun = Sun{};
  scene.animation.sunLight = 0;
  scene.lights.push_back({"sun", DirectionalLight{}});
  PointLight p;
  scene.lights.push_back({"orbiting", p});
  scene.animation.orbits.push_back({1, glm::vec3(0.0f), 2.0f, 8.0f, 0.0f});
  animate(scene, 2.0f);  // a quarter turn
  expectNear(std::get<PointLight>(scene.lights[1].kind).position, glm::vec3(0.0f, 0.0f, 2.0f));
  expectNear(std::get<DirectionalLight>(scene.lights[0].kind).direction,
             scene.animation.sun->at(2.0f).direction);
  EXPECT_TRUE(scene.ambient);
}

}  // namespace
}  // namespace illum
