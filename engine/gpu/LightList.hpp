#pragma once
#include "frame/ShadowLayout.hpp"
#include "gl/Buffer.hpp"
#include "scene/Light.hpp"
#include "shared/bindings.h"

#include <vector>

namespace illum {

// The scene's lights packed for the GPU in view space, grouped by the volume that bounds them, so
// each group is one instanced draw: [full screen | sphere volumes | cone volumes]. The full-screen
// group (`directional`, uDirectionalCount in the shaders) holds the directional lights and any
// light whose reach passes kLargestVolume.
class LightList {
public:
  struct Range {
    int first = 0, count = 0;
  };

  enum class Volume {
    Fullscreen = VOLUME_FULLSCREEN,
    Sphere = VOLUME_SPHERE,
    Cone = VOLUME_CONE
  };  // also the group order
  static Volume volumeOf(const Light& light);

  // `shadows` gives each casting light its first shadow map (GpuLight::radiance.w).
  void update(const std::vector<Light>& lights, const glm::dmat4& view, float cutoff,
              const ShadowLayout& shadows);

  const gl::Buffer& buffer() const { return buffer_; }
  // The scene's light `index` as packed (view space), and the view it was packed for.
  const gpu::GpuLight& light(int index) const {
    return packed_[static_cast<std::size_t>(slots_[static_cast<std::size_t>(index)])];
  }
  const glm::dmat4& view() const { return view_; }
  Range directional, spheres, cones;
  int size() const { return static_cast<int>(packed_.size()); }

  // Spots wider than this are bounded by a sphere: a cone's base grows as tan(outer).
  static constexpr float kWidestConeVolume = 1.2f;  // radians, ~69 degrees
  // The largest reach drawn as a volume: 1000 times the scene-file coordinate bound, and far from
  // where a volume's vertices would overflow single precision.
  static constexpr float kLargestVolume = 1e10f;

private:
  std::vector<gpu::GpuLight> packed_;
  std::vector<int> slots_;  // per scene light: its index in packed_
  glm::dmat4 view_{1.0};
  gl::Buffer buffer_;
};

}  // namespace illum
