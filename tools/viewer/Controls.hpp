#pragma once
#include "OrbitCamera.hpp"
#include "frame/RenderSettings.hpp"
#include "scene/Scene.hpp"

#include <optional>
#include <string>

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
  Screenshot,
  Help,
  Quit,
};

// GLFW key codes and modifier bits; nullopt for keys that do nothing.
std::optional<Action> actionFor(int key, int mods);

struct ViewerState {
  RenderSettings settings;
  std::size_t light = 0;    // the selected light
  float lightScale = 1.0f;  // generated lights x this
  bool sunPaused = false;
  float sunSpeed = 1.0f;  // scene seconds per second
  float step = 0.1f;      // how far a key moves a light or the camera (scene units)
  // Requests for the loop, which clears them.
  bool screenshot = false, help = false, quit = false, resetCamera = false;
};

void apply(Action action, ViewerState& state, Scene& scene, OrbitCamera& camera);

// The key reference (printed by H, and in docs/usage.md).
const char* keyHelp();
// What the title bar shows after the frame time.
std::string describe(const ViewerState& state, const Scene& scene);

}  // namespace illum::viewer
