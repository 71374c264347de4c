#include "gl/RenderState.hpp"

namespace illum::gl {

namespace {
void enable(GLenum cap, bool on) { on ? glEnable(cap) : glDisable(cap); }
}  // namespace

void RenderState::apply() const {
  enable(GL_DEPTH_TEST, depthTest);
  glDepthFunc(depthFunc);
  glDepthMask(depthWrite ? GL_TRUE : GL_FALSE);
  enable(GL_DEPTH_CLAMP, depthClamp);
  enable(GL_CULL_FACE, cull != Cull::None);
  glCullFace(cull == Cull::Front ? GL_FRONT : GL_BACK);
  glFrontFace(frontFaceClockwise ? GL_CW : GL_CCW);
  enable(GL_BLEND, additiveBlend);
  glBlendFunc(GL_ONE, GL_ONE);
  glBlendEquation(GL_FUNC_ADD);
}

}  // namespace illum::gl
