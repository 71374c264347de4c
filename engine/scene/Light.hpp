#pragma once
#include "shared/light_data.h"  // shaders/shared: one struct for C++ and GLSL

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <variant>

namespace illum {

// The parts every punctual light has (KHR_lights_punctual): colour and intensity, used as written.
struct LightColor {
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
  float peak() const;  // intensity x max(colour): what the cutoff radius is measured against
};

// Shared by point and spot lights: range given by the file, else the cutoff radius
// (docs/lighting.md).
struct LocalLight : LightColor {
  glm::vec3 position{0.0f};    // world space
  std::optional<float> range;  // absent: derived from the cutoff threshold
  float effectiveRange(float cutoff) const;
};

class PointLight : public LocalLight {
public:
  gpu::GpuLight pack(const glm::dmat4& view, float cutoff) const;
};

class SpotLight : public LocalLight {
public:
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // world space, unit: the direction it shines along
  float innerCone = 0.0f;                  // radians
  float outerCone = 0.785398163f;          // radians, KHR default pi/4
  float exponent = 0.0f;                   // the seed's spot exponent (0: KHR smooth cone only)

  float coneScale() const;
  float coneOffset() const;
  gpu::GpuLight pack(const glm::dmat4& view, float cutoff) const;
};

class DirectionalLight : public LightColor {
public:
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // world space, unit: the direction it shines along
  bool fixedToCamera = false;  // direction in view space: it turns with the camera (default light)
  gpu::GpuLight pack(const glm::dmat4& view, float cutoff) const;
};

struct Light {
  std::string name;
  std::variant<PointLight, SpotLight, DirectionalLight> kind;
  // extras.illum.castShadows (glTF) or "castShadows" (scene files): its visibility is modelled
  bool castShadows = false;

  int type() const;  // LIGHT_* constant
  // Puts it where its node's world transform does: at the origin, shining down local -Z.
  void place(const glm::mat4& world);
  gpu::GpuLight pack(const glm::dmat4& view, float cutoff) const {
    return std::visit([&](const auto& l) { return l.pack(view, cutoff); }, kind);
  }
};

}  // namespace illum
