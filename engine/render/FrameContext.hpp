#pragma once
#include "gl/Handle.hpp"
#include "gl/RenderState.hpp"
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
  glm::dmat4 view;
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
  // Starts a deferred lighting pass that draws: binds its target (with the depth attached for the
  // GREATER test, unless the layout reads the depth as a texture), clears it to the background, binds
  // the G-buffer and the lights, and returns the render state. Depth GREATER against the G-buffer
  // depth (a far-plane triangle, or a volume's back faces) reaches exactly the pixels with geometry
  // inside the volume's depth span; without it the shaders skip the background themselves.
  gl::RenderState beginLighting() const {
    const gl::Framebuffer& target = targets.layout.positionFromDepth() ? targets.hdrColorFbo : targets.hdrFbo;
    target.bind();
    glClearNamedFramebufferfv(target.id(), GL_COLOR, 0, &background.r);
    bindGBuffer();
    lights.buffer().bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_LIGHTS);
    return {.depthTest = !targets.layout.positionFromDepth(), .depthFunc = GL_GREATER, .depthWrite = false, .depthClamp = true};
  }
  // The HDR target as shaders that load or store it as an image see it: the "HDR_IMAGE_FORMAT <layout
  // qualifier>" define, and the largest finite value it holds (sums beyond it saturate there, ToneMapPass).
  struct HdrImageFormat {
    std::string define;
    float largest;
  };
  HdrImageFormat hdrImageFormat() const {
    switch (targets.hdr.format()) {
      case GL_RGBA32F: return {"HDR_IMAGE_FORMAT rgba32f", 3.4e38f};
      case GL_R11F_G11F_B10F: return {"HDR_IMAGE_FORMAT r11f_g11f_b10f", 64512.0f};  // blue's largest (red, green: 65024)
      default: return {"HDR_IMAGE_FORMAT rgba16f", 65504.0f};
    }
  }
  // The shader variant of the current view: the light-count view counts instead of shading.
  std::vector<std::string> viewDefines() const {
    return settings.view == View::LightCount ? std::vector<std::string>{"LIGHT_COUNT"} : std::vector<std::string>{};
  }
};

}  // namespace illum
