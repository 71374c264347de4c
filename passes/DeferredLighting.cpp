#include "passes/DeferredLighting.hpp"

namespace illum {

void declareDeferredLighting(const FrameSetup& setup, PassBuilder& io) {
  for (const auto& c : setup.layout.channels) io.read(resource::gbuffer(c.name));
  io.read(resource::kDepth);
  io.read(resource::kLights);
  io.createTexture(resource::kHdr, setup.settings.hdrFormat);
}

gl::RenderState beginDeferredLighting(const FrameContext& frame) {
  const bool depthTest = !frame.layout.positionFromDepth();
  const gl::Framebuffer& target =
      frame.target({resource::kHdr}, depthTest ? resource::kDepth : std::string());
  target.bind();
  glClearNamedFramebufferfv(target.id(), GL_COLOR, 0, &frame.background.r);
  frame.bindGBuffer();
  frame.bindLights();
  return {.depthTest = depthTest, .depthFunc = GL_GREATER, .depthWrite = false, .depthClamp = true};
}

}  // namespace illum
