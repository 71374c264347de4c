#pragma once
#include "scene/Keyframes.hpp"
#include "scene/Sun.hpp"

#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

namespace illum {

struct Scene;

// A generated light circling a centre in the horizontal plane.
struct LightOrbit {
  int light = 0;  // index into Scene::lights
  glm::vec3 centre{0.0f};
  float radius = 1.0f;
  float period = 10.0f;  // seconds per turn; negative turns the other way
  float phase = 0.0f;    // radians
};

// What changes with time: orbiting lights, the sun (a directional light in Scene::lights), and the
// glTF animations (which pose Scene::hierarchy).
struct Animation {
  std::vector<LightOrbit> orbits;
  std::optional<Sun> sun;
  int sunLight = -1;
  std::vector<Clip> clips;
  std::vector<bool> playing;  // per clip: --animation's choice, all by default
};

// Moves the scene to time `seconds`: light positions, the sun's light, the ambient and the sky,
// and the poses of the playing glTF animations with everything their nodes carry.
void animate(Scene& scene, float seconds);

// Which clips play for `--animation` NAME, INDEX, all or none; throws Error naming the choices.
std::vector<bool> chooseClips(const std::vector<Clip>& clips, const std::string& choice);

}  // namespace illum
