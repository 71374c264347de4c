#pragma once
#include "frame/FrameContext.hpp"

namespace illum {

// The scene's opaque and alpha-mask queues, what the G-buffer and forward passes draw (the blended
// queue is TransparentPass's).
void drawScene(const FrameContext& frame, const gl::Program& program);

}  // namespace illum
