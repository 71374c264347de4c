#pragma once
#include "render/FrameContext.hpp"

namespace illum {

// What every forward pass does: clear the HDR target and depth, then draw the scene with `program`
// (mesh-drawing vertex stage, all the scene's lights in one storage buffer).
void drawForward(const FrameContext& frame, const gl::Program& program);

}  // namespace illum
