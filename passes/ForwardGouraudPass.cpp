#include "passes/ForwardGouraudPass.hpp"

#include "passes/ForwardPass.hpp"

namespace illum {

void ForwardGouraudPass::declare(const FrameSetup& setup, PassBuilder& io) const {
  declareForward(setup, io);
}

void ForwardGouraudPass::execute(const FrameContext& frame) {
  const bool flat = frame.settings.path == RenderPath::GouraudFlat;
  drawForward(frame, frame.shaders.program(
                         "gouraud.vert", "gouraud.frag",
                         flat ? std::vector<std::string>{"FLAT"} : std::vector<std::string>{}));
}

}  // namespace illum
