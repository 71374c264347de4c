#pragma once
#include "frame/FrameContext.hpp"

namespace illum {

// The camera's view of the frame, what every pass but a shadow map's draws from.
DrawView cameraView(const FrameContext& frame);

// The scene's opaque and alpha-mask queues from the camera, what the G-buffer and forward passes
// draw (the blended queue is TransparentPass's).
void drawScene(const FrameContext& frame, const gl::Program& program);

}  // namespace illum
