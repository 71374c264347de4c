#pragma once
#include "gl/Buffer.hpp"
#include "gl/Handle.hpp"

#include <glm/vec3.hpp>
#include <vector>

namespace illum {

struct VolumeMesh {
  std::vector<glm::vec3> vertices;  // triangle list, counter-clockwise seen from outside
};

// The tessellation the lighting pass uses. Coarser volumes shade a few more pixels, finer ones cost
// more triangles per light: time a change with `illum bench` on hundreds of lights.
inline constexpr int kLightSphereSubdivisions = 1;  // 80 faces, circumradius 1.07
inline constexpr int kLightConeSegments = 16;

// A subdivided icosahedron scaled so that its faces lie outside the unit sphere: it encloses the
// sphere.
VolumeMesh unitSphereVolume(int subdivisions);
// A cone with apex at the origin, axis +z, height 1 and base radius 1, its polygon enclosing the
// circle.
VolumeMesh unitConeVolume(int segments);

// A light volume on the GPU: positions only, drawn instanced, one instance per light.
class GpuVolume {
public:
  explicit GpuVolume(const VolumeMesh& mesh);
  void drawInstanced(int instances) const;

private:
  gl::Buffer vertices_;
  gl::VertexArrayHandle vao_;
  GLsizei count_ = 0;
};

}  // namespace illum
