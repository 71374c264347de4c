#include "scene/Animation.hpp"

#include "scene/Pose.hpp"
#include "scene/Scene.hpp"
#include "util/Errors.hpp"
#include "util/Printable.hpp"

#include <cmath>
#include <numbers>

namespace illum {

void animate(Scene& scene, float seconds) {
  for (const auto& orbit : scene.animation.orbits) {
    auto* local = std::get_if<PointLight>(&scene.lights[orbit.light].kind);
    LocalLight* light = local ? static_cast<LocalLight*>(local)
                              : std::get_if<SpotLight>(&scene.lights[orbit.light].kind);
    const float angle = orbit.phase + 2.0f * std::numbers::pi_v<float> * seconds / orbit.period;
    light->position =
        orbit.centre + orbit.radius * glm::vec3(std::cos(angle), 0.0f, std::sin(angle));
  }
  if (scene.animation.sun && scene.animation.sunLight >= 0) {
    const Sun::State s = scene.animation.sun->at(seconds);
    auto& light = std::get<DirectionalLight>(scene.lights[scene.animation.sunLight].kind);
    light.direction = s.direction;
    light.color = s.color;
    light.intensity = 1.0f;
    scene.ambient = s.ambient;
    scene.background = s.sky;
  }
  poseHierarchy(scene, seconds);
}

std::vector<bool> chooseClips(const std::vector<Clip>& clips, const std::string& choice) {
  std::vector<bool> playing(clips.size(), choice != "none");
  if (choice == "all" || choice == "none") return playing;
  std::fill(playing.begin(), playing.end(), false);
  // an index first, then a name: the panel names clips by index, whatever they are called
  for (const bool byIndex : {true, false})
    for (std::size_t i = 0; i < clips.size(); ++i)
      if (byIndex ? std::to_string(i) == choice : clips[i].name == choice) {
        playing[i] = true;
        return playing;
      }
  std::string names;
  for (std::size_t i = 0; i < clips.size(); ++i)
    names += (i ? ", " : "") + std::to_string(i) + " " + excerpt(clips[i].name);
  throw Error("--animation " + excerpt(choice) + ": " +
              (clips.empty() ? "the scene has no animations"
                             : "no animation of that name or index (" + names + "; or all, none)"));
}

}  // namespace illum
