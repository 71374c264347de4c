#include "Controls.hpp"

#include "scene/SceneFile.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"

#include <fmt/format.h>
#include <algorithm>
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
    case GLFW_KEY_S: return Action::FlyBack;
    case GLFW_KEY_A: return Action::FlyLeft;
    case GLFW_KEY_D: return Action::FlyRight;
    case GLFW_KEY_E: return Action::FlyUp;
    case GLFW_KEY_Q: return Action::FlyDown;
    case GLFW_KEY_R: return Action::ResetCamera;
    case GLFW_KEY_F12: return Action::Screenshot;
    case GLFW_KEY_H: return Action::Help;
    case GLFW_KEY_ESCAPE: return Action::Quit;
    default: return std::nullopt;
  }
}

namespace {

constexpr View kViews[] = {View::Final,    View::Albedo,    View::Normal,  View::Depth,
                           View::Position, View::Material,  View::Ambient, View::Diffuse,
                           View::Specular, View::LightCount};

// The next view in the cycle that the current path can show (G-buffer views need the deferred
// path).
View cycleView(const RenderSettings& s, int direction) {
  const int n = static_cast<int>(std::size(kViews));
  int i = static_cast<int>(std::find(std::begin(kViews), std::end(kViews), s.view) -
                           std::begin(kViews));
  for (int k = 0; k < n; ++k) {
    i = (i + direction + n) % n;
    RenderSettings candidate = s;
    candidate.view = kViews[i];
    if (s.path == RenderPath::Deferred || !candidate.gbufferView()) return kViews[i];
  }
  return View::Final;
}

void setPath(RenderSettings& s, RenderPath path, std::optional<ShadingModel> model) {
  s.path = path;
  if (model) s.model = model;
  if (path != RenderPath::Deferred && s.gbufferView()) s.view = View::Final;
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
}

template <class F>
void withLight(Scene& scene, std::size_t index, F f) {
  if (index < scene.lights.size()) std::visit(f, scene.lights[index].kind);
}

}  // namespace

void apply(Action action, ViewerState& state, Scene& scene, OrbitCamera& camera) {
  RenderSettings& s = state.settings;
  const float step = state.step;
  const bool haveLight = state.light < scene.lights.size();
  switch (action) {
    case Action::Gouraud: setPath(s, RenderPath::Gouraud, std::nullopt); break;
    case Action::GouraudFlat: setPath(s, RenderPath::GouraudFlat, std::nullopt); break;
    case Action::Phong: setPath(s, RenderPath::Deferred, ShadingModel::Phong); break;
    case Action::BlinnPhong: setPath(s, RenderPath::Deferred, ShadingModel::BlinnPhong); break;
    case Action::Toon: setPath(s, RenderPath::Deferred, ShadingModel::Toon); break;
    case Action::ToggleToonSpecular: s.toonSpecular = !s.toonSpecular; break;
    case Action::NextView: s.view = cycleView(s, +1); break;
    case Action::PreviousView: s.view = cycleView(s, -1); break;
    case Action::NextToneMap:
      s.tonemap = static_cast<ToneMap>((static_cast<int>(s.tonemap) + 1) % 3);
      break;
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
        if constexpr (requires { l.outerCone; }) {
          const float ratio = l.outerCone > 0.0f ? l.innerCone / l.outerCone : 0.0f;
          l.outerCone = std::clamp(l.outerCone + (action == Action::WiderSpot ? 0.05f : -0.05f),
                                   0.02f, 1.5707963f);
          l.innerCone = ratio * l.outerCone;
        }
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
    case Action::FasterSun: state.sunSpeed *= 2.0f; break;
    case Action::SlowerSun: state.sunSpeed /= 2.0f; break;
    case Action::FlyForward: camera.fly({0, 0, step}); break;
    case Action::FlyBack: camera.fly({0, 0, -step}); break;
    case Action::FlyLeft: camera.fly({-step, 0, 0}); break;
    case Action::FlyRight: camera.fly({step, 0, 0}); break;
    case Action::FlyUp: camera.fly({0, step, 0}); break;
    case Action::FlyDown: camera.fly({0, -step, 0}); break;
    case Action::ResetCamera: state.resetCamera = true; break;
    case Action::Screenshot: state.screenshot = true; break;
    case Action::Help: state.help = true; break;
    case Action::Quit: state.quit = true; break;
  }
}

const char* keyHelp() {
  return R"(illum view: keys
  1 Gouraud   2 Gouraud flat   3 Phong   4 Blinn-Phong   5 toon   Shift+5 toon specular on/off
  G / Shift+G   next / previous view (final, albedo, normal, depth, position, material,
                ambient, diffuse, specular, light count)
  T             next tone map (clamp, reinhard, aces)
  Tab           select the next light
  arrows, PageUp/PageDown   move it (a directional light turns)
  + / -         its intensity x1.25 / /1.25
  [ / ]         a spot's cone narrower / wider      ; / '   its exponent -1 / +1
  , / .         every material's shininess /2 / x2
  L / Shift+L   double / halve the generated lights
  P             pause the sun (and orbits)   O / Shift+O   time twice as fast / slow
  mouse drag    orbit   wheel   zoom   W A S D Q E   fly   R   back to the scene's camera
  F12           screenshot (PNG)   H   this help   Esc   quit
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
