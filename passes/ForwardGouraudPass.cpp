#include "passes/ForwardGouraudPass.hpp"

#include "gl/Debug.hpp"
#include "passes/ForwardPass.hpp"

namespace illum {

void ForwardGouraudPass::execute(const FrameContext& frame) {
  gl::DebugGroup group("ForwardGouraudPass");
  const bool flat = frame.settings.path == RenderPath::GouraudFlat;
  drawForward(frame, frame.shaders.program("gouraud.vert", "gouraud.frag",
                                           flat ? std::vector<std::string>{"FLAT"} : std::vector<std::string>{}));
}

}  // namespace illum
