#include "scene/Camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace illum {

bool Camera::place(const glm::mat4& nodeWorld) {
  const glm::vec3 up(nodeWorld[1]), back(nodeWorld[2]);
  if (!(glm::length(back) > 1e-12f &&
        glm::length(glm::cross(up, back)) > 1e-12f * glm::length(back) * glm::length(up)))
    return false;
  const glm::vec3 z = glm::normalize(back);
  const glm::vec3 x = glm::normalize(glm::cross(up, z));
  world = glm::mat4(glm::vec4(x, 0.0f), glm::vec4(glm::cross(z, x), 0.0f), glm::vec4(z, 0.0f),
                    nodeWorld[3]);
  return true;
}

glm::dmat4 Camera::view() const { return glm::inverse(glm::dmat4(world)); }

glm::mat4 Camera::projection(float aspect) const {
  if (ymag) return glm::ortho(-*ymag * aspect, *ymag * aspect, -*ymag, *ymag, znear, zfar.value());
  return zfar ? glm::perspective(yfov, aspect, znear, *zfar)
              : glm::infinitePerspective(yfov, aspect, znear);
}

Camera Camera::framing(const Bounds& bounds, float aspect, float yfov) {
  Camera camera;
  camera.yfov = yfov;
  const glm::vec3 center = bounds.valid() ? bounds.center() : glm::vec3(0.0f);
  const float radius = bounds.valid() ? std::max(bounds.radius(), 1e-3f) : 1.0f;
  // The narrower of the two fields of view decides the distance at which the bounding sphere fits.
  const float halfFov =
      std::min(camera.yfov, 2.0f * std::atan(std::tan(camera.yfov / 2) * aspect)) / 2;
  const float distance = radius / std::sin(halfFov) * 1.05f;
  const glm::vec3 direction = glm::normalize(glm::vec3(0.0f, 0.35f, 1.0f));
  const glm::vec3 eye = center + direction * distance;
  camera.world = glm::inverse(glm::lookAt(eye, center, glm::vec3(0, 1, 0)));
  camera.znear = std::max(distance - radius * 1.5f, distance * 1e-3f);
  camera.zfar = distance + radius * 1.5f;
  return camera;
}

}  // namespace illum
