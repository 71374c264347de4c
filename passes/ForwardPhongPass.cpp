#include "passes/ForwardPhongPass.hpp"

#include "gl/Debug.hpp"
#include "passes/ForwardPass.hpp"

namespace illum {

void ForwardPhongPass::execute(const FrameContext& frame) {
  gl::DebugGroup group("ForwardPhongPass");
  drawForward(frame, frame.shaders.program("mesh.vert", "forward_phong.frag"));
}

}  // namespace illum
