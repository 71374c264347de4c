#pragma once
#include "gl/Buffer.hpp"
#include "gpu/ShaderLibrary.hpp"
#include "scene/Scene.hpp"

#include <vector>

namespace illum {

// The vertices of the scene's skinned and morphed instances, posed on the GPU (shaders/pose.comp)
// whenever an instance's pose changes: one dispatch per posed instance and primitive writes the
// vertex and tangent streams its draws read instead of the rest ones. Made only for a scene that
// has such instances.
class GpuPoses {
public:
  // A primitive's rest streams, which GpuScene uploaded.
  struct RestStreams {
    const gl::Buffer& vertices;
    const gl::Buffer* tangents;  // null: none
  };
  GpuPoses(const Scene& scene, const std::vector<std::vector<RestStreams>>& rest);

  bool posed(std::size_t instance) const { return slots_[instance] >= 0; }
  const gl::Buffer& vertices(std::size_t instance, std::size_t primitive) const;
  const gl::Buffer& tangents(std::size_t instance, std::size_t primitive) const;
  // Poses every instance whose joints or weights changed since the last call.
  void update(ShaderLibrary& shaders);

private:
  struct Skinning {  // per mesh primitive: what pose.comp reads besides the rest streams
    gl::Buffer joints, weights, deltas;
  };
  struct Posed {  // per posed instance
    std::size_t instance;
    gl::Buffer jointMatrices;
    std::vector<gl::Buffer> vertices, tangents;  // per primitive
    Pose last;  // what they were posed with; none yet: empty bounds
    bool current = false;
  };
  const Scene& scene_;
  std::vector<std::vector<RestStreams>> rest_;
  std::vector<std::vector<Skinning>> skinning_;  // per mesh (of posed instances), per primitive
  std::vector<int> slots_;                       // per instance: index into posed_, or -1
  std::vector<Posed> posed_;
};

}  // namespace illum
