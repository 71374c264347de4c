#pragma once
#include "gl/Buffer.hpp"
#include "gl/Handle.hpp"
#include "gl/Program.hpp"
#include "gl/Texture.hpp"
#include "scene/Scene.hpp"

#include <vector>

namespace illum {

// The scene's meshes and textures on the GPU, and the one way to draw them: every pass that draws
// geometry (G-buffer, forward) goes through draw(), so they set the same uniforms and cull the same faces.
class GpuScene {
public:
  explicit GpuScene(const Scene& scene);

  // Draws every instance with `program` (a mesh-drawing vertex stage + a material.glsl fragment stage).
  // `modelViewNormals` transforms normals by the model-view matrix instead of the normal matrix: wrong
  // under non-uniform scale, and there only to show why (the report's picture).
  void draw(const gl::Program& program, const glm::dmat4& view, bool modelViewNormals = false) const;

private:
  struct GpuPrimitive {
    gl::VertexArrayHandle vao;
    gl::Buffer vertices, indices;
    GLsizei indexCount = 0;
    int material = -1;
    bool hasTexcoords = false;
  };
  void setMaterial(const gl::Program& program, const GpuPrimitive& primitive) const;

  const Scene& scene_;
  std::vector<std::vector<GpuPrimitive>> meshes_;  // per Scene::meshes, per primitive
  std::vector<gl::Texture2D> textures_;            // per Scene::textures; id 0: no usable image
};

}  // namespace illum
