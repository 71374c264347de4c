#pragma once
#include "gl/Buffer.hpp"
#include "gl/Handle.hpp"
#include "gl/Program.hpp"
#include "gl/Texture.hpp"
#include "gpu/GpuPoses.hpp"
#include "scene/Scene.hpp"

#include <glm/vec3.hpp>
#include <optional>
#include <tuple>
#include <vector>

namespace illum {

// The draw queues, by the material's alpha mode. Opaque and alpha-mask draws are sorted front to
// back (hidden fragments fail the depth test early), blended ones back to front (over what is
// behind them).
enum class DrawQueue { Opaque, Mask, Blend };
// A draw's queue is its material's alpha mode.
static_assert(static_cast<int>(DrawQueue::Opaque) == static_cast<int>(AlphaMode::Opaque) &&
              static_cast<int>(DrawQueue::Mask) == static_cast<int>(AlphaMode::Mask) &&
              static_cast<int>(DrawQueue::Blend) == static_cast<int>(AlphaMode::Blend));

// Where a pass draws the scene from: the camera, or a light for its shadow map. The model-view
// matrix of each draw is formed from `view` in double precision.
struct DrawView {
  glm::dmat4 view{1.0};
  glm::mat4 projection{1.0f};
};

// What a draw sets besides the transforms.
struct DrawOptions {
  bool materials = true;      // bind each draw's material (a depth-only opaque draw reads none)
  bool cullBackFaces = true;  // single-sided back faces (glTF); a shadow map keeps both sides
  // Normals by the model-view matrix instead of the normal matrix: wrong under non-uniform scale,
  // and there only to show why (the report's picture).
  bool modelViewNormals = false;
};

// The scene's meshes, materials and textures on the GPU, and the one way to draw them: every pass
// that draws geometry (G-buffer, forward, shadow maps) goes through draw(), so they transform and
// cull alike. The materials are one uniform buffer, uploaded with the scene, of which each draw
// binds its own (BINDING_MATERIAL); the pass's projection is a uniform block (BINDING_VIEW).
class GpuScene {
public:
  // `gpuSrgbDecode`: sRGB textures decoded by the GPU even where its decode is not exact
  // (RenderSettings::gpuSrgbDecode).
  GpuScene(const Scene& scene, bool gpuSrgbDecode);

  // One primitive of one instance.
  struct Draw {
    int instance, mesh, primitive;
    glm::vec3 center;       // of its mesh's bounds (its node's), in the mesh's space
    double distance = 0.0;  // from the camera, set by sort()
  };
  // Poses the skinned and morphed instances as the scene's poses now are (once per frame, before
  // any draw; nothing where no pose changed).
  void pose(ShaderLibrary& shaders);
  // Orders the queues for this view, by the distance of each draw's bounds centre (once per frame).
  void sort(const glm::dmat4& view);
  // The material textures' anisotropic filtering (RenderSettings::anisotropy).
  void setAnisotropy(int level) const;
  const std::vector<Draw>& queue(DrawQueue queue) const { return queues_[static_cast<int>(queue)]; }
  Bounds bounds() const { return scene_.bounds(); }  // world space, of every instance

  // Draws a queue with `program` (a mesh-drawing vertex stage, and a fragment stage that reads
  // material_params.glsl where options.materials is set) from `view`. Culling is set per draw over
  // the pass's render state; the next pass applies its own.
  void draw(const gl::Program& program, const DrawView& view, DrawQueue queue,
            const DrawOptions& options = {}) const;

private:
  struct GpuPrimitive {
    gl::VertexArrayHandle vao;
    gl::Buffer vertices, indices, colors, tangents, texcoords1;  // streams: where it has them
    GLsizei indexCount = 0;
    int material = -1;
    bool hasTexcoords = false, hasTexcoords1 = false, hasTangents = false, hasColors = false;
    // What setMaterial reads: a draw with the same needs no new material uniforms.
    auto materialKey() const {
      return std::tuple(material, hasTexcoords, hasTexcoords1, hasTangents, hasColors);
    }
  };
  void setMaterial(const gl::Program& program, const GpuPrimitive& primitive) const;
  // A vertex array over the primitive's streams, with `vertices` and `tangents` as its positions,
  // normals, UVs and tangents: the rest ones, or an instance's posed ones.
  static gl::VertexArrayHandle vertexArray(const GpuPrimitive& g, const gl::Buffer& vertices,
                                           const gl::Buffer* tangents);
  void makePoses();

  const Scene& scene_;
  gl::Buffer
      materials_;  // GpuMaterial per Scene::materials (and the default), materialStride_ apart
  std::size_t materialStride_ = 0;
  mutable gl::Buffer view_;                        // ViewData of the current draw()
  std::vector<Draw> queues_[3];                    // by DrawQueue
  std::vector<std::vector<GpuPrimitive>> meshes_;  // per Scene::meshes, per primitive
  std::optional<GpuPoses> poses_;                  // where instances are skinned or morphed
  std::vector<std::vector<gl::VertexArrayHandle>> posedVaos_;  // per instance, per primitive
  // Per Scene::textures: its image uploaded as colour (sRGB: base colour, emissive) and as data
  // (linear: normal, occlusion), each only where a material reads it so (-1: none, or no usable
  // image), and its sampler.
  struct GpuTexture {
    int srgb = -1, linear = -1, sampler = -1;
  };
  std::vector<GpuTexture> textures_;
  std::vector<gl::Texture> images_;
  std::vector<gl::Sampler> samplers_;
};

}  // namespace illum
