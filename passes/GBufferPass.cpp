#include "passes/GBufferPass.hpp"

#include "gl/Debug.hpp"
#include "gl/RenderState.hpp"

namespace illum {

void GBufferPass::execute(const FrameContext& frame) {
  gl::DebugGroup group("GBufferPass");
  frame.targets.gbufferFbo.bind();
  gl::RenderState{.depthTest = true, .depthFunc = GL_LESS, .depthWrite = true}.apply();
  const float zero[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < frame.targets.gbuffer.size(); ++i)
    glClearNamedFramebufferfv(frame.targets.gbufferFbo.id(), GL_COLOR, static_cast<GLint>(i), zero);
  glClearNamedFramebufferfi(frame.targets.gbufferFbo.id(), GL_DEPTH_STENCIL, 0, 1.0f, 0);
  frame.scene.draw(frame.shaders.program("mesh.vert", "gbuffer.frag"), frame.view, frame.settings.modelViewNormals);
}

}  // namespace illum
