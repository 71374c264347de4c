#pragma once
#include "gl/Gl.hpp"

namespace illum::gl {

// The whole fixed-function state of a draw, applied at once (sokol_gfx's pipeline state is the
// model): every field is set by apply(), so no pass inherits what the previous one left. The
// defaults are the state a fullscreen pass wants: no depth, no culling, no blending, every colour
// channel written.
struct RenderState {
  enum class Cull { None, Back, Front };
  struct Blend {
    bool enabled = false;
    GLenum source = GL_ONE, destination = GL_ZERO;  // the same factors for colour and alpha
    GLenum equation = GL_FUNC_ADD;
  };
  static constexpr Blend kAdditive{true, GL_ONE, GL_ONE, GL_FUNC_ADD};  // light accumulation
  // premultiplied colour over what is behind it (transparency)
  static constexpr Blend kPremultipliedOver{true, GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_FUNC_ADD};

  bool depthTest = false;
  GLenum depthFunc = GL_LESS;
  bool depthWrite = false;
  bool depthClamp = false;
  float depthBiasSlope = 0.0f, depthBiasConstant = 0.0f;  // glPolygonOffset; both 0: no bias
  Cull cull = Cull::None;
  bool frontFaceClockwise = false;
  Blend blend{};  // an initializer, so designated initialisers may leave it out
  bool colorWrite[4] = {true, true, true, true};

  void apply() const;
};

}  // namespace illum::gl
