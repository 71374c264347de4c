#pragma once
#include "frame/FrameContext.hpp"

namespace illum {

// Every queue of the scene drawn opaque, opaque and alpha-mask draws first: what the G-buffer and
// forward passes draw until blended surfaces have a pass of their own.
void drawScene(const FrameContext& frame, const gl::Program& program);

}  // namespace illum
