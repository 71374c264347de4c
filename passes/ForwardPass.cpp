#include "passes/ForwardPass.hpp"

#include "gl/RenderState.hpp"

namespace illum {

void drawForward(const FrameContext& frame, const gl::Program& program) {
  frame.targets.hdrFbo.bind();
  gl::RenderState{.depthTest = true, .depthFunc = GL_LESS, .depthWrite = true}.apply();
  glClearNamedFramebufferfv(frame.targets.hdrFbo.id(), GL_COLOR, 0, &frame.background.r);
  glClearNamedFramebufferfi(frame.targets.hdrFbo.id(), GL_DEPTH_STENCIL, 0, 1.0f, 0);
  frame.lights.buffer().bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_LIGHTS);
  program.set("uLightCount", frame.lights.size());
  frame.scene.draw(program, frame.view, frame.settings.modelViewNormals);
}

}  // namespace illum
