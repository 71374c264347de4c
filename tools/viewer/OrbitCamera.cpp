#include "OrbitCamera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace illum::viewer {

namespace {
glm::vec3 towardEye(float yaw, float pitch) {
  return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw)};
}
}  // namespace

OrbitCamera OrbitCamera::from(const Camera& camera, float distance) {
  OrbitCamera o;
  o.lens = camera;
  o.distance = std::max(distance, 1e-3f);
  const glm::vec3 eye(camera.world[3]);
  const glm::vec3 back =
      glm::normalize(glm::vec3(camera.world[2]));  // the camera looks down its -z
  o.target = eye - back * o.distance;
  o.pitch = std::asin(std::clamp(back.y, -1.0f, 1.0f));
  o.yaw = std::atan2(back.x, back.z);
  return o;
}

Camera OrbitCamera::camera() const {
  Camera c = lens;
  const glm::vec3 eye = target + distance * towardEye(yaw, pitch);
  c.world = glm::inverse(glm::lookAt(eye, target, glm::vec3(0, 1, 0)));
  return c;
}

void OrbitCamera::orbit(float dx, float dy) {
  yaw -= dx;
  // short of the poles, where lookAt's up degenerates
  pitch = std::clamp(pitch + dy, -1.55f, 1.55f);
}

void OrbitCamera::zoom(float steps) {
  distance = std::clamp(distance * std::pow(0.9f, steps), 1e-3f, 1e7f);
}

void OrbitCamera::fly(const glm::vec3& local) {
  const glm::vec3 forward = -towardEye(yaw, pitch);
  const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
  target += local.x * right + local.y * glm::vec3(0, 1, 0) + local.z * forward;
}

}  // namespace illum::viewer
