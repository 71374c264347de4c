#pragma once
#include "scene/Bounds.hpp"

#include <glm/mat4x4.hpp>
#include <optional>

namespace illum {

// A perspective or orthographic camera: the world transform of its node and the glTF projection
// parameters.
struct Camera {
  glm::mat4 world{1.0f};  // camera-to-world; looks down its local -Z
  static constexpr float kDefaultYfov = 0.785398163f;
  float yfov = kDefaultYfov;  // radians (perspective)
  std::optional<float> ymag;  // orthographic: the view's half-height (the half-width is ymag x
                              // the output's aspect ratio; glTF's xmag is ignored)
  float znear = 0.1f;
  std::optional<float> zfar;  // absent: infinite far plane (perspective only)

  // Takes the position and orientation of its node's world transform, without its scale: lighting
  // happens in view space, so the view must be rigid. False (and unchanged) where the transform
  // is singular and gives no direction.
  bool place(const glm::mat4& nodeWorld);

  // double: composed with model transforms before the result goes to float
  glm::dmat4 view() const;
  glm::mat4 projection(float aspect) const;

  // Frames `bounds` from the front (+Z), a little above, so the whole box fits the narrower field
  // of view (`yfov` vertically).
  static Camera framing(const Bounds& bounds, float aspect, float yfov = kDefaultYfov);
};

}  // namespace illum
