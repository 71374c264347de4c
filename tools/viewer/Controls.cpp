#include "Controls.hpp"

#include "scene/SceneFile.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace illum::viewer {

std::optional<Action> actionFor(int key, int mods) {
  const bool shift = mods & GLFW_MOD_SHIFT;
  switch (key) {
    case GLFW_KEY_1: return Action::Gouraud;
    case GLFW_KEY_2: return Action::GouraudFlat;
    case GLFW_KEY_3: return Action::Phong;
    case GLFW_KEY_4: return Action::BlinnPhong;
    case GLFW_KEY_5: return shift ? Action::ToggleToonSpecular : Action::Toon;
    case GLFW_KEY_G: return shift ? Action::PreviousView : Action::NextView;
    case GLFW_KEY_T: return Action::NextToneMap;
    case GLFW_KEY_F: return shift ? Action::NextSupersample : Action::NextEdgeFilter;
    case GLFW_KEY_V: return Action::ToggleShadows;
    case GLFW_KEY_TAB: return Action::NextLight;
    case GLFW_KEY_LEFT: return Action::LightLeft;
    case GLFW_KEY_RIGHT: return Action::LightRight;
    case GLFW_KEY_UP: return Action::LightForward;
    case GLFW_KEY_DOWN: return Action::LightBack;
    case GLFW_KEY_PAGE_UP: return Action::LightUp;
    case GLFW_KEY_PAGE_DOWN: return Action::LightDown;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD: return Action::Brighter;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: return Action::Dimmer;
    case GLFW_KEY_LEFT_BRACKET: return Action::NarrowerSpot;
    case GLFW_KEY_RIGHT_BRACKET: return Action::WiderSpot;
    case GLFW_KEY_SEMICOLON: return Action::LowerExponent;
    case GLFW_KEY_APOSTROPHE: return Action::HigherExponent;
    case GLFW_KEY_COMMA: return Action::LessShiny;
    case GLFW_KEY_PERIOD: return Action::MoreShiny;
    case GLFW_KEY_L: return shift ? Action::FewerLights : Action::MoreLights;
    case GLFW_KEY_P: return Action::PauseSun;
    case GLFW_KEY_O: return shift ? Action::SlowerSun : Action::FasterSun;
    case GLFW_KEY_W: return Action::FlyForward;
    case GLFW_KEY_S: return mods & GLFW_MOD_CONTROL ? Action::SaveScene : Action::FlyBack;
    case GLFW_KEY_A: return Action::FlyLeft;
    case GLFW_KEY_D: return Action::FlyRight;
    case GLFW_KEY_E: return Action::FlyUp;
    case GLFW_KEY_Q: return Action::FlyDown;
    case GLFW_KEY_R: return Action::ResetCamera;
    case GLFW_KEY_F1: return Action::TogglePanel;
    case GLFW_KEY_F12: return Action::Screenshot;
    case GLFW_KEY_H: return Action::Help;
    case GLFW_KEY_ESCAPE: return Action::Quit;
    default: return std::nullopt;
  }
}

namespace {

std::string keyName(int key) {
  if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) return std::string(1, char('0' + key - GLFW_KEY_0));
  if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) return std::string(1, char('A' + key - GLFW_KEY_A));
  if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F12) return fmt::format("F{}", key - GLFW_KEY_F1 + 1);
  switch (key) {
    case GLFW_KEY_TAB: return "Tab";
    case GLFW_KEY_ESCAPE: return "Esc";
    case GLFW_KEY_LEFT: return "Left";
    case GLFW_KEY_RIGHT: return "Right";
    case GLFW_KEY_UP: return "Up";
    case GLFW_KEY_DOWN: return "Down";
    case GLFW_KEY_PAGE_UP: return "PageUp";
    case GLFW_KEY_PAGE_DOWN: return "PageDown";
    case GLFW_KEY_EQUAL: return "+";
    case GLFW_KEY_MINUS: return "-";
    case GLFW_KEY_LEFT_BRACKET: return "[";
    case GLFW_KEY_RIGHT_BRACKET: return "]";
    case GLFW_KEY_SEMICOLON: return ";";
    case GLFW_KEY_APOSTROPHE: return "'";
    case GLFW_KEY_COMMA: return ",";
    case GLFW_KEY_PERIOD: return ".";
    default: return "";  // the keypad's twins of named keys
  }
}

// Every named key and modifier that does something, with what it does.
template <class F>
void forEachBinding(F f) {
  for (int key = GLFW_KEY_SPACE; key <= GLFW_KEY_LAST; ++key)
    for (int mods : {0, GLFW_MOD_SHIFT, GLFW_MOD_CONTROL})
      if (const auto action = actionFor(key, mods); action && !keyName(key).empty())
        if (mods == 0 || actionFor(key, 0) != action)  // a modifier that changes nothing is no key
          f(*action, (mods & GLFW_MOD_SHIFT ? "Shift+" : mods ? "Ctrl+" : "") + keyName(key));
}

std::string joined(const std::vector<std::string>& keys) {
  std::string out;
  for (const auto& k : keys) out += (out.empty() ? "" : ", ") + k;
  return out;
}

}  // namespace

std::string keysFor(Action action) {
  std::vector<std::string> keys;
  forEachBinding([&](Action a, const std::string& key) {
    if (a == action) keys.push_back(key);
  });
  return joined(keys);
}

std::string keysForOption(const std::string& option) {
  std::vector<std::string> keys;
  forEachBinding([&](Action a, const std::string& key) {
    for (const auto& c : changesOf(a))
      if (c.option == option && std::find(keys.begin(), keys.end(), key) == keys.end())
        keys.push_back(key);
  });
  return joined(keys);
}

std::vector<cli::Change> changesOf(Action action) {
  switch (action) {
    case Action::Gouraud: return {{"--path", "gouraud"}};
    case Action::GouraudFlat: return {{"--path", "gouraud-flat"}};
    case Action::Phong: return {{"--path", "deferred"}, {"--model", "phong"}};
    case Action::BlinnPhong: return {{"--path", "deferred"}, {"--model", "blinn-phong"}};
    case Action::Toon: return {{"--path", "deferred"}, {"--model", "toon"}};
    case Action::ToggleToonSpecular: return {{"--no-toon-specular", "toggle"}};
    case Action::NextView: return {{"--view", "next"}};
    case Action::PreviousView: return {{"--view", "previous"}};
    case Action::NextToneMap: return {{"--tonemap", "next"}};
    case Action::NextEdgeFilter: return {{"--edge-filter", "next"}};
    case Action::NextSupersample: return {{"--supersample", "next"}};
    case Action::ToggleShadows: return {{"--shadows", "next"}};
    default: return {};
  }
}

void moveLight(Scene& scene, std::size_t index, const glm::vec3& delta) {
  for (auto& orbit : scene.animation.orbits)
    // an orbiting light moves its orbit
    if (orbit.light == static_cast<int>(index)) orbit.centre += delta;
  std::visit(
      [&](auto& l) {
        if constexpr (requires { l.position; }) {
          l.position += delta;
        } else {  // a directional light turns instead: left/right about y, forward/back about x
          const glm::mat4 turn =
              glm::rotate(glm::rotate(glm::mat4(1.0f), delta.x, glm::vec3(0, 1, 0)), delta.z,
                          glm::vec3(1, 0, 0));
          l.direction = glm::normalize(glm::vec3(turn * glm::vec4(l.direction, 0.0f)));
        }
      },
      scene.lights[index].kind);
  keepInRange(scene.lights[index]);
}

void setOuterCone(SpotLight& spot, float outer) {
  const float ratio = spot.outerCone > 0.0f ? spot.innerCone / spot.outerCone : 0.0f;
  spot.outerCone = std::clamp(outer, 0.02f, 1.5707963f);
  spot.innerCone = ratio * spot.outerCone;
}

namespace {

float within(float v, float lo, float hi) { return std::isnan(v) ? lo : std::clamp(v, lo, hi); }

}  // namespace

void keepInRange(Light& light) {
  std::visit(
      [](auto& l) {
        for (int c = 0; c < 3; ++c) l.color[c] = within(l.color[c], 0.0f, 1e6f);
        l.intensity = within(l.intensity, 0.0f, 1e9f);
        if constexpr (requires { l.position; }) {
          for (int c = 0; c < 3; ++c) l.position[c] = within(l.position[c], -1e7f, 1e7f);
          if (l.range) l.range = within(*l.range, 1e-6f, 1e9f);
        }
        if constexpr (requires { l.direction; })
          if (!(glm::length(l.direction) > 1e-6f) || !std::isfinite(glm::length(l.direction)))
            l.direction = glm::vec3(0.0f, -1.0f, 0.0f);
        if constexpr (requires { l.outerCone; }) {
          l.outerCone = within(l.outerCone, 0.02f, 1.5707963f);
          l.innerCone = within(l.innerCone, 0.0f, l.outerCone);
          l.exponent = within(l.exponent, 0.0f, 1e4f);
        }
      },
      light.kind);
}

namespace {

template <class F>
void withLight(Scene& scene, std::size_t index, F f) {
  if (index >= scene.lights.size()) return;
  std::visit(f, scene.lights[index].kind);
  keepInRange(scene.lights[index]);
}

}  // namespace

void apply(Action action, ViewerState& state, Scene& scene, OrbitCamera& camera) {
  RenderSettings& s = state.settings;
  const float step = state.step;
  const bool haveLight = state.light < scene.lights.size();
  for (const auto& change : changesOf(action)) cli::apply(change, s);
  switch (action) {
    case Action::NextLight:
      state.light = scene.lights.empty() ? 0 : (state.light + 1) % scene.lights.size();
      break;
    case Action::LightLeft:
      if (haveLight) moveLight(scene, state.light, {-step, 0, 0});
      break;
    case Action::LightRight:
      if (haveLight) moveLight(scene, state.light, {step, 0, 0});
      break;
    case Action::LightForward:
      if (haveLight) moveLight(scene, state.light, {0, 0, -step});
      break;
    case Action::LightBack:
      if (haveLight) moveLight(scene, state.light, {0, 0, step});
      break;
    case Action::LightUp:
      if (haveLight) moveLight(scene, state.light, {0, step, 0});
      break;
    case Action::LightDown:
      if (haveLight) moveLight(scene, state.light, {0, -step, 0});
      break;
    case Action::Brighter:
      withLight(scene, state.light, [](auto& l) { l.intensity *= 1.25f; });
      break;
    case Action::Dimmer:
      withLight(scene, state.light, [](auto& l) { l.intensity /= 1.25f; });
      break;
    case Action::NarrowerSpot:
    case Action::WiderSpot:
      withLight(scene, state.light, [&](auto& l) {
        if constexpr (requires { l.outerCone; })
          setOuterCone(l, l.outerCone + (action == Action::WiderSpot ? 0.05f : -0.05f));
      });
      break;
    case Action::LowerExponent:
    case Action::HigherExponent:
      withLight(scene, state.light, [&](auto& l) {
        if constexpr (requires { l.exponent; })
          l.exponent =
              std::max(0.0f, l.exponent + (action == Action::HigherExponent ? 1.0f : -1.0f));
      });
      break;
    case Action::LessShiny:
    case Action::MoreShiny:
      for (auto& m : scene.materials)
        m.shininess =
            clampShininess(m.specularExponent() * (action == Action::MoreShiny ? 2.0f : 0.5f));
      break;
    case Action::MoreLights:
    case Action::FewerLights:
      if (!scene.generators.empty()) {
        const float scale = std::clamp(
            state.lightScale * (action == Action::MoreLights ? 2.0f : 0.5f), 1.0f / 64.0f, 64.0f);
        if (scale == state.lightScale)
          log::info("the generated lights stay at x{} (L and Shift+L go from x1/64 to x64)", scale);
        try {
          regenerateLights(scene, scale);
          state.lightScale = scale;
        } catch (const Error& e) {
          log::warn("{}", e.what());  // past the light limit: the lights stay as they are
        }
        state.light = std::min(state.light, scene.lights.empty() ? 0 : scene.lights.size() - 1);
      }
      break;
    case Action::PauseSun: state.sunPaused = !state.sunPaused; break;
    case Action::FasterSun: state.sunSpeed = std::min(state.sunSpeed * 2.0f, kFastestClock); break;
    case Action::SlowerSun: state.sunSpeed = std::max(state.sunSpeed / 2.0f, kSlowestClock); break;
    case Action::FlyForward: camera.fly({0, 0, step}); break;
    case Action::FlyBack: camera.fly({0, 0, -step}); break;
    case Action::FlyLeft: camera.fly({-step, 0, 0}); break;
    case Action::FlyRight: camera.fly({step, 0, 0}); break;
    case Action::FlyUp: camera.fly({0, step, 0}); break;
    case Action::FlyDown: camera.fly({0, -step, 0}); break;
    case Action::ResetCamera: state.resetCamera = true; break;
    case Action::TogglePanel: state.panel = !state.panel; break;
    case Action::SaveScene: state.save = true; break;
    case Action::Screenshot: state.screenshot = true; break;
    case Action::Help: state.help = true; break;
    case Action::Quit: state.quit = true; break;
    default: break;  // a change of the settings alone
  }
}

const char* keyHelp() {
  return R"(illum view: keys
  1 Gouraud   2 Gouraud flat   3 Phong   4 Blinn-Phong   5 toon   Shift+5 toon specular on/off
  G / Shift+G   next / previous view (final, albedo, normal, depth, position, material,
                ambient, diffuse, specular, shadows, shadow maps, light count)
  T             next tone map (clamp, reinhard, aces, pbr-neutral)
  F / Shift+F   next edge filter (none, fxaa) / next supersampling (1, 2, 3, 4, 6, 8 a side)
  Tab           select the next light
  arrows, PageUp/PageDown   move it (a directional light turns)
  + / -         its intensity x1.25 / /1.25
  [ / ]         a spot's cone narrower / wider      ; / '   its exponent -1 / +1
  , / .         every material's shininess /2 / x2
  L / Shift+L   double / halve the generated lights
  P             pause the clock (sun, orbits, animations)   O / Shift+O   twice as fast / slow
  mouse drag    orbit   wheel   zoom   W A S D Q E   fly   R   back to the scene's camera
  F1            the panel on/off   Ctrl+S   save the camera and lights as a scene file
  F12           screenshot (PNG, without the panel)   H   this help   Esc   quit
)";
}

std::string describe(const ViewerState& state, const Scene& scene) {
  const auto& s = state.settings;
  std::string light = "no lights";
  if (state.light < scene.lights.size()) {
    const int type = scene.lights[state.light].type();
    light = fmt::format("light {}/{} ({})", state.light + 1, scene.lights.size(),
                        type == LIGHT_POINT  ? "point"
                        : type == LIGHT_SPOT ? "spot"
                                             : "directional");
  }
  return fmt::format("{}, {}, {}, {} - {}", toString(s.path),
                     s.model ? toString(*s.model) : "per material", toString(s.view),
                     toString(s.tonemap), light);
}

}  // namespace illum::viewer
