#include "passes/ForwardPhongPass.hpp"

#include "passes/ForwardPass.hpp"

namespace illum {

void ForwardPhongPass::declare(const FrameSetup& setup, PassBuilder& io) const {
  declareForward(setup, io);
}

void ForwardPhongPass::execute(const FrameContext& frame) {
  drawForward(frame, frame.shaders.program("mesh.vert", "forward_phong.frag"));
}

}  // namespace illum
