// The viewer's keys, as data: each key of the README maps to its action, and each action changes the
// state, the scene or the camera as the README says. No window needed.
#include "scene/SceneFile.hpp"
#include "support/Models.hpp"
#include "viewer/Controls.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace illum::viewer {
namespace {

TEST(ControlsTest, EveryDocumentedKeyHasItsAction) {
  const struct {
    int key, mods;
    Action action;
  } keys[] = {
      {GLFW_KEY_1, 0, Action::Gouraud}, {GLFW_KEY_2, 0, Action::GouraudFlat}, {GLFW_KEY_3, 0, Action::Phong},
      {GLFW_KEY_4, 0, Action::BlinnPhong}, {GLFW_KEY_5, 0, Action::Toon}, {GLFW_KEY_5, GLFW_MOD_SHIFT, Action::ToggleToonSpecular},
      {GLFW_KEY_G, 0, Action::NextView}, {GLFW_KEY_G, GLFW_MOD_SHIFT, Action::PreviousView}, {GLFW_KEY_TAB, 0, Action::NextLight},
      {GLFW_KEY_LEFT, 0, Action::LightLeft}, {GLFW_KEY_RIGHT, 0, Action::LightRight}, {GLFW_KEY_UP, 0, Action::LightForward},
      {GLFW_KEY_DOWN, 0, Action::LightBack}, {GLFW_KEY_PAGE_UP, 0, Action::LightUp}, {GLFW_KEY_PAGE_DOWN, 0, Action::LightDown},
      {GLFW_KEY_EQUAL, GLFW_MOD_SHIFT, Action::Brighter}, {GLFW_KEY_KP_ADD, 0, Action::Brighter}, {GLFW_KEY_MINUS, 0, Action::Dimmer},
      {GLFW_KEY_LEFT_BRACKET, 0, Action::NarrowerSpot}, {GLFW_KEY_RIGHT_BRACKET, 0, Action::WiderSpot},
      {GLFW_KEY_SEMICOLON, 0, Action::LowerExponent}, {GLFW_KEY_APOSTROPHE, 0, Action::HigherExponent},
      {GLFW_KEY_COMMA, 0, Action::LessShiny}, {GLFW_KEY_PERIOD, 0, Action::MoreShiny}, {GLFW_KEY_L, 0, Action::MoreLights},
      {GLFW_KEY_L, GLFW_MOD_SHIFT, Action::FewerLights}, {GLFW_KEY_P, 0, Action::PauseSun}, {GLFW_KEY_O, 0, Action::FasterSun},
      {GLFW_KEY_O, GLFW_MOD_SHIFT, Action::SlowerSun}, {GLFW_KEY_T, 0, Action::NextToneMap}, {GLFW_KEY_F12, 0, Action::Screenshot},
      {GLFW_KEY_H, 0, Action::Help}, {GLFW_KEY_R, 0, Action::ResetCamera}, {GLFW_KEY_W, 0, Action::FlyForward},
      {GLFW_KEY_S, 0, Action::FlyBack}, {GLFW_KEY_A, 0, Action::FlyLeft}, {GLFW_KEY_D, 0, Action::FlyRight},
      {GLFW_KEY_E, 0, Action::FlyUp}, {GLFW_KEY_Q, 0, Action::FlyDown}, {GLFW_KEY_ESCAPE, 0, Action::Quit},
  };
  for (const auto& k : keys) EXPECT_EQ(actionFor(k.key, k.mods), k.action) << "key " << k.key << " mods " << k.mods;
  EXPECT_FALSE(actionFor(GLFW_KEY_Z, 0));
}

struct Fixture : ::testing::Test {
  Scene scene = loadScene(test::sample("spots.scene.json"));
  ViewerState state;
  OrbitCamera camera = OrbitCamera::from(*scene.camera, 10.0f);
  void press(Action a) { apply(a, state, scene, camera); }
};

using ControlsActionTest = Fixture;

TEST_F(ControlsActionTest, PathsModelsViewsAndToneMaps) {
  press(Action::Gouraud);
  EXPECT_EQ(state.settings.path, RenderPath::Gouraud);
  press(Action::NextView);  // Gouraud has no G-buffer: albedo .. material are skipped
  EXPECT_EQ(state.settings.view, View::Ambient);
  press(Action::Toon);
  EXPECT_EQ(state.settings.path, RenderPath::Deferred);
  EXPECT_EQ(state.settings.model, ShadingModel::Toon);
  press(Action::ToggleToonSpecular);
  EXPECT_FALSE(state.settings.toonSpecular);
  press(Action::PreviousView);
  EXPECT_EQ(state.settings.view, View::Material);
  press(Action::GouraudFlat);  // a G-buffer view falls back to final on a forward path
  EXPECT_EQ(state.settings.view, View::Final);
  press(Action::NextToneMap);
  EXPECT_EQ(state.settings.tonemap, ToneMap::Reinhard);
}

TEST_F(ControlsActionTest, TheSelectedLightMovesBrightensAndReshapes) {
  press(Action::NextLight);  // light 1: the course's spot (light 0 is the moon)
  ASSERT_EQ(state.light, 1u);
  auto& spot = std::get<SpotLight>(scene.lights[1].kind);
  const glm::vec3 before = spot.position;
  const float intensity = spot.intensity, outer = spot.outerCone, exponent = spot.exponent;
  press(Action::LightRight);
  press(Action::LightUp);
  EXPECT_NEAR(glm::length(spot.position - before - glm::vec3(state.step, state.step, 0)), 0.0f, 1e-6f);
  press(Action::Brighter);
  EXPECT_FLOAT_EQ(spot.intensity, intensity * 1.25f);
  press(Action::NarrowerSpot);
  EXPECT_NEAR(spot.outerCone, outer - 0.05f, 1e-6f);
  press(Action::HigherExponent);
  EXPECT_FLOAT_EQ(spot.exponent, exponent + 1.0f);
  const float shininess = scene.materials[0].specularExponent();
  press(Action::LessShiny);
  EXPECT_FLOAT_EQ(scene.materials[0].specularExponent(), shininess / 2.0f);
}

TEST_F(ControlsActionTest, GeneratedLightsDoubleAndHalve) {
  scene = loadScene(test::sample("many_lights.scene.json"));
  ASSERT_EQ(scene.lights.size(), 400u);
  press(Action::MoreLights);
  EXPECT_EQ(scene.lights.size(), 800u);
  press(Action::FewerLights);
  press(Action::FewerLights);
  EXPECT_EQ(scene.lights.size(), 200u);
  EXPECT_EQ(scene.animation.orbits.size(), 200u);
}

TEST_F(ControlsActionTest, SunClockAndCamera) {
  press(Action::PauseSun);
  EXPECT_TRUE(state.sunPaused);
  press(Action::FasterSun);
  press(Action::FasterSun);
  press(Action::SlowerSun);
  EXPECT_FLOAT_EQ(state.sunSpeed, 2.0f);
  const glm::vec3 target = camera.target;
  press(Action::FlyUp);
  EXPECT_NEAR(camera.target.y - target.y, state.step, 1e-6f);
  press(Action::ResetCamera);
  press(Action::Screenshot);
  press(Action::Quit);
  EXPECT_TRUE(state.resetCamera && state.screenshot && state.quit);
}

TEST(OrbitCameraTest, TakesOverTheScenesCameraUnchanged) {
  const Scene scene = loadScene(test::sample("spots.scene.json"));
  const Camera original = *scene.camera;
  const Camera again = OrbitCamera::from(original, 7.0f).camera();
  for (int c = 0; c < 4; ++c)
    EXPECT_NEAR(glm::length(glm::vec3(again.world[c]) - glm::vec3(original.world[c])), 0.0f, 1e-4f) << "column " << c;
}

}  // namespace
}  // namespace illum::viewer
