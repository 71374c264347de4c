#pragma once
#include "OrbitCamera.hpp"
#include "frame/RenderSettings.hpp"
#include "illum/FrameOptions.hpp"
#include "scene/Scene.hpp"

#include <optional>
#include <string>
#include <vector>

namespace illum::viewer {

// Everything a key can do. The mapping from keys (actionFor) and the effect of each action (apply)
// are plain functions of data, tested without a window.
enum class Action {
  Gouraud,
  GouraudFlat,
  Phong,
  BlinnPhong,
  Toon,
  ToggleToonSpecular,
  NextView,
  PreviousView,
  NextToneMap,
  NextEdgeFilter,
  NextSupersample,
  ToggleShadows,
  NextLight,
  LightLeft,
  LightRight,
  LightForward,
  LightBack,
  LightUp,
  LightDown,
  Brighter,
  Dimmer,
  NarrowerSpot,
  WiderSpot,
  LowerExponent,
  HigherExponent,
  LessShiny,
  MoreShiny,
  MoreLights,
  FewerLights,
  PauseSun,
  FasterSun,
  SlowerSun,
  FlyForward,
  FlyBack,
  FlyLeft,
  FlyRight,
  FlyUp,
  FlyDown,
  ResetCamera,
  TogglePanel,
  SaveScene,
  Screenshot,
  Help,
  Quit,
};

// GLFW key codes and modifier bits; nullopt for keys that do nothing.
std::optional<Action> actionFor(int key, int mods);
// The keys that do `action`, or that change the option `option` of the table, as the docs spell
// them ("3, 4, 5"), for the panel.
std::string keysFor(Action action);
std::string keysForOption(const std::string& option);
// What an action does to the frame's settings, as rows of the options table (cli::frameOptions);
// empty for an action that changes something else.
std::vector<cli::Change> changesOf(Action action);

// The clock's speed (O, Shift+O, the panel) stays within these, so the scene's time stays finite.
inline constexpr float kSlowestClock = 1.0f / 64, kFastestClock = 64.0f;

struct ViewerState {
  RenderSettings settings;
  std::size_t light = 0;    // the selected light
  float lightScale = 1.0f;  // generated lights x this
  float time = 0.0f;        // the scene's clock (the sun, the orbits)
  bool sunPaused = false;
  float sunSpeed = 1.0f;  // scene seconds per second
  float step = 0.1f;      // how far a key moves a light or the camera (scene units)
  bool panel = true;      // F1
  // Requests for the loop, which clears them.
  bool screenshot = false, help = false, quit = false, resetCamera = false, save = false;
};

void apply(Action action, ViewerState& state, Scene& scene, OrbitCamera& camera);

// The light edits that keys and the panel share.
void moveLight(Scene& scene, std::size_t index, const glm::vec3& delta);  // a directional turns
void setOuterCone(SpotLight& spot, float outer);  // clamped, keeping inner/outer
// Keeps an edited light within what a scene file may hold (docs/scene-files.md), NaN-free: neither
// a key pressed a thousand times nor a value typed into the panel makes an infinite light.
void keepInRange(Light& light);

// The key reference (printed by H, and in docs/usage.md).
const char* keyHelp();
// What the title bar shows after the frame time.
std::string describe(const ViewerState& state, const Scene& scene);

}  // namespace illum::viewer
