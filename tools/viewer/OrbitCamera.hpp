#pragma once
#include "scene/Camera.hpp"

namespace illum::viewer {

// The viewer's camera: orbits a target (mouse drag), zooms toward it (wheel), flies with it
// (WASD/QE).
struct OrbitCamera {
  glm::vec3 target{0.0f};
  float distance = 5.0f;
  float yaw = 0.0f, pitch = 0.0f;  // radians; yaw 0 looks down -z
  Camera lens;                     // yfov, znear, zfar of the scene's camera

  // Takes over `camera`, orbiting the point `distance` in front of it.
  static OrbitCamera from(const Camera& camera, float distance);
  Camera camera() const;

  void orbit(float dx, float dy);    // radians
  void zoom(float steps);            // positive: closer
  void fly(const glm::vec3& local);  // x right, y up, z forward, in scene units
};

}  // namespace illum::viewer
