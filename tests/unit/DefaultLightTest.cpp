#include "scene/DefaultLight.hpp"
#include "scene/SceneFile.hpp"
#include "support/Models.hpp"

#include <gtest/gtest.h>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>

namespace illum::test {
namespace {

Scene sceneFile(const std::string& name, const std::string& json) {
  const auto path = std::filesystem::temp_directory_path() / ("illum_" + name + ".scene.json");
  std::ofstream(path) << json;
  return loadScene(path);
}

TEST(DefaultLightTest, ASceneWithoutLightsGetsExactlyOneFixedToTheCamera) {
  Scene scene = loadScene(testData("gltf/Box/glTF/Box.gltf"));
  ASSERT_TRUE(scene.lights.empty());
  ASSERT_TRUE(addDefaultLight(scene));
  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_EQ(scene.fixedLights, 1u);
  const auto* d = std::get_if<DirectionalLight>(&scene.lights[0].kind);
  ASSERT_NE(d, nullptr);
  EXPECT_TRUE(d->fixedToCamera);
  EXPECT_EQ(d->color, glm::vec3(1.0f));
  EXPECT_EQ(d->intensity, 1.0f);
  // Whatever the view, the light travels along view-space normalize(1, -1, -2).
  const glm::dmat4 view = glm::lookAt(glm::dvec3(3, 2, 5), glm::dvec3(0.0), glm::dvec3(0, 1, 0));
  const glm::vec3 expected = glm::normalize(glm::vec3(1, -1, -2));
  const gpu::GpuLight packed = scene.lights[0].pack(view, 1.0f / 256);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(packed.directionType[k], expected[k], 1e-6);
  // A world-space directional light does turn with the view: the flag is what fixes it.
  DirectionalLight world = *d;
  world.fixedToCamera = false;
  EXPECT_GT(glm::length(glm::vec3(world.pack(view, 1.0f / 256).directionType) - expected), 0.1f);
  EXPECT_FALSE(addDefaultLight(scene)) << "a second call must not add another";
}

TEST(DefaultLightTest, ASceneWithAnyLightOrTheKeyOffGetsNone) {
  Scene lit = sceneFile("default_light_lit", R"({"objects": [{"shape": "box"}],
      "lights": [{"type": "point", "position": [0, 2, 0]}]})");
  EXPECT_FALSE(addDefaultLight(lit));
  EXPECT_EQ(lit.lights.size(), 1u);
  Scene generated = sceneFile("default_light_generated", R"({"objects": [{"shape": "box"}],
      "lights": [{"generate": "random", "count": 4}]})");
  regenerateLights(generated, 0.0f);
  EXPECT_FALSE(addDefaultLight(generated)) << "a generator is a light source, even scaled to 0";
  Scene sun = sceneFile("default_light_sun", R"({"objects": [{"shape": "box"}], "sun": {}})");
  EXPECT_FALSE(addDefaultLight(sun));
  Scene off =
      sceneFile("default_light_off", R"({"objects": [{"shape": "box"}], "defaultLight": false})");
  EXPECT_FALSE(off.defaultLight);
  EXPECT_FALSE(addDefaultLight(off));
  EXPECT_TRUE(off.lights.empty());
  Scene on = sceneFile("default_light_on", R"({"objects": [{"shape": "box"}]})");
  EXPECT_TRUE(addDefaultLight(on));
}

}  // namespace
}  // namespace illum::test
