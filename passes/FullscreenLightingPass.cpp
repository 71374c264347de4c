#include "passes/FullscreenLightingPass.hpp"

#include "gl/Debug.hpp"
#include "gl/RenderState.hpp"

namespace illum {

void FullscreenLightingPass::execute(const FrameContext& frame) {
  gl::DebugGroup group("FullscreenLightingPass");
  const gl::Framebuffer& target = frame.lightingTarget();
  target.bind();
  glClearNamedFramebufferfv(target.id(), GL_COLOR, 0, &frame.background.r);
  frame.bindGBuffer();
  frame.lights.buffer().bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_LIGHTS);
  // The far-plane triangle with depth GREATER reaches exactly the pixels with geometry.
  gl::RenderState{.depthTest = !frame.targets.layout.positionFromDepth(), .depthFunc = GL_GREATER,
                  .depthWrite = false, .depthClamp = true}.apply();
  const bool count = frame.settings.view == View::LightCount;
  const auto& program = frame.shaders.program("fullscreen.vert", "lighting_all.frag",
                                              count ? std::vector<std::string>{"LIGHT_COUNT"} : std::vector<std::string>{});
  program.set("uLightCount", frame.lights.size());
  program.use();
  frame.drawFullscreen();
}

}  // namespace illum
