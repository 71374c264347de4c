#pragma once
#include "gl/Gl.hpp"

namespace illum::gl {

// The whole fixed-function state a pass needs, applied at once so nothing leaks between passes.
struct RenderState {
  enum class Cull { None, Back, Front };
  bool depthTest = false;
  GLenum depthFunc = GL_LESS;
  bool depthWrite = false;
  bool depthClamp = false;
  Cull cull = Cull::None;
  bool frontFaceClockwise = false;
  bool additiveBlend = false;

  void apply() const;
};

}  // namespace illum::gl
