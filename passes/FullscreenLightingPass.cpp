#include "passes/FullscreenLightingPass.hpp"

#include "gl/Debug.hpp"

namespace illum {

void FullscreenLightingPass::execute(const FrameContext& frame) {
  gl::DebugGroup group("FullscreenLightingPass");
  frame.beginLighting().apply();
  const auto& program = frame.shaders.program("fullscreen.vert", "lighting_all.frag", frame.viewDefines());
  program.set("uLightCount", frame.lights.size());
  program.use();
  frame.drawFullscreen();
}

}  // namespace illum
