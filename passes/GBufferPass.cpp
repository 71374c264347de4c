#include "passes/GBufferPass.hpp"

#include "passes/SceneDraw.hpp"

namespace illum {

void GBufferPass::declare(const FrameSetup& setup, PassBuilder& io) const {
  io.read(resource::kScene);
  for (const auto& c : setup.layout.channels) io.createTexture(resource::gbuffer(c.name), c.format);
  io.createTexture(resource::kDepth, setup.layout.depthFormat);
  io.read(resource::kDepth);  // its own depth test
}

void GBufferPass::execute(const FrameContext& frame) {
  std::vector<std::string> channels;
  for (const auto& c : frame.layout.channels) channels.push_back(resource::gbuffer(c.name));
  const gl::Framebuffer& target = frame.target(channels, resource::kDepth);
  target.bind();
  gl::RenderState{.depthTest = true, .depthFunc = GL_LESS, .depthWrite = true}.apply();
  const float zero[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < channels.size(); ++i)
    glClearNamedFramebufferfv(target.id(), GL_COLOR, static_cast<GLint>(i), zero);
  glClearNamedFramebufferfi(target.id(), GL_DEPTH_STENCIL, 0, 1.0f, 0);
  drawScene(frame, frame.shaders.program("mesh.vert", "gbuffer.frag"));
}

}  // namespace illum
