#pragma once
#include "frame/FrameContext.hpp"

namespace illum {

// What every forward pass shares.
// Reads the scene and the lights, creates the HDR target and a depth of its own to test against.
void declareForward(const FrameSetup& setup, PassBuilder& io);
// Clears the HDR target and depth, then draws the scene with `program` (mesh-drawing vertex stage,
// all the scene's lights in one storage buffer).
void drawForward(const FrameContext& frame, const gl::Program& program);

}  // namespace illum
