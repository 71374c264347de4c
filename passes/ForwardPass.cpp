#include "passes/ForwardPass.hpp"

#include "passes/SceneDraw.hpp"

namespace illum {

void declareForward(const FrameSetup& setup, PassBuilder& io) {
  io.read(resource::kScene);
  io.readLights();
  io.createTexture(resource::kHdr, setup.settings.hdrFormat);
  io.createTexture(resource::kDepth, setup.layout.depthFormat);
  io.read(resource::kDepth);  // its own depth test
}

void drawForward(const FrameContext& frame, const gl::Program& program) {
  const gl::Framebuffer& target = frame.target({resource::kHdr}, resource::kDepth);
  target.bind();
  gl::RenderState{.depthTest = true, .depthFunc = GL_LESS, .depthWrite = true}.apply();
  glClearNamedFramebufferfv(target.id(), GL_COLOR, 0, &frame.background.r);
  glClearNamedFramebufferfi(target.id(), GL_DEPTH_STENCIL, 0, 1.0f, 0);
  frame.bindLights();
  program.set("uLightCount", frame.lights().size());
  drawScene(frame, program);
}

}  // namespace illum
