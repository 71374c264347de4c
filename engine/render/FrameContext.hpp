#pragma once
#include "gl/Handle.hpp"
#include "render/FrameTargets.hpp"
#include "render/GpuScene.hpp"
#include "render/LightList.hpp"
#include "render/RenderSettings.hpp"
#include "render/ShaderLibrary.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

namespace illum {

// What a pass may read while it executes: built by the Renderer once per frame.
struct FrameContext {
  const RenderSettings& settings;
  const GpuScene& scene;
  const LightList& lights;
  FrameTargets& targets;
  ShaderLibrary& shaders;
  glm::mat4 view;
  glm::mat4 projection;
  glm::vec4 background;  // the HDR clear colour: the scene's sky in the final view, else 0
  glm::vec2 depthRange;  // nearest and farthest view distance of the scene bounds (debug views)
  float extent;          // scene radius (debug views)
  GLuint emptyVao;       // core profile needs a VAO bound even for attribute-less draws

  void drawFullscreen(int instances = 1) const {
    glBindVertexArray(emptyVao);
    glDrawArraysInstanced(GL_TRIANGLES, 0, 3, instances);
  }
  // The G-buffer channels at their units and the depth at GBUFFER_DEPTH_UNIT (7, common/gbuffer.glsl).
  void bindGBuffer() const {
    for (std::size_t i = 0; i < targets.gbuffer.size(); ++i) targets.gbuffer[i].bind(static_cast<GLuint>(i));
    targets.depth.bind(7);
  }
  // Where lighting passes draw: with the depth attached for the GREATER test, unless they read it.
  const gl::Framebuffer& lightingTarget() const {
    return targets.layout.positionFromDepth() ? targets.hdrColorFbo : targets.hdrFbo;
  }
};

}  // namespace illum
