#include "passes/ToneMapPass.hpp"

#include "gl/Debug.hpp"
#include "gl/RenderState.hpp"

namespace illum {

void ToneMapPass::execute(const FrameContext& frame) {
  gl::DebugGroup group("ToneMapPass");
  frame.targets.ldrFbo.bind();
  gl::RenderState{}.apply();
  frame.targets.hdr.bind(0);
  const auto& program = frame.shaders.program("fullscreen.vert", "tonemap.frag");
  program.use();
  program.set("uExposure", frame.settings.exposure);
  program.set("uOperator", static_cast<int>(frame.settings.tonemap));
  frame.drawFullscreen();
}

}  // namespace illum
