#include "gl/RenderState.hpp"

namespace illum::gl {

namespace {
void enable(GLenum cap, bool on) { on ? glEnable(cap) : glDisable(cap); }
GLboolean glBool(bool b) { return b ? GL_TRUE : GL_FALSE; }
}  // namespace

void RenderState::apply() const {
  enable(GL_DEPTH_TEST, depthTest);
  glDepthFunc(depthFunc);
  glDepthMask(glBool(depthWrite));
  enable(GL_DEPTH_CLAMP, depthClamp);
  const bool bias = depthBiasSlope != 0.0f || depthBiasConstant != 0.0f;
  enable(GL_POLYGON_OFFSET_FILL, bias);
  glPolygonOffset(depthBiasSlope, depthBiasConstant);
  enable(GL_CULL_FACE, cull != Cull::None);
  glCullFace(cull == Cull::Front ? GL_FRONT : GL_BACK);
  glFrontFace(frontFaceClockwise ? GL_CW : GL_CCW);
  enable(GL_BLEND, blend.enabled);
  glBlendFunc(blend.source, blend.destination);
  glBlendEquation(blend.equation);
  glColorMask(glBool(colorWrite[0]), glBool(colorWrite[1]), glBool(colorWrite[2]),
              glBool(colorWrite[3]));
}

}  // namespace illum::gl
