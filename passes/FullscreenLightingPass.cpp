#include "passes/FullscreenLightingPass.hpp"

#include "passes/DeferredLighting.hpp"

namespace illum {

void FullscreenLightingPass::declare(const FrameSetup& setup, PassBuilder& io) const {
  declareDeferredLighting(setup, io);
}

void FullscreenLightingPass::execute(const FrameContext& frame) {
  beginDeferredLighting(frame).apply();
  const auto& program =
      frame.shaders.program("fullscreen.vert", "lighting_all.frag", frame.viewDefines());
  program.set("uLightCount", frame.lights().size());
  program.use();
  frame.drawFullscreen();
}

}  // namespace illum
