#include "passes/DebugViewPass.hpp"

#include "gl/Debug.hpp"
#include "gl/RenderState.hpp"

#include <algorithm>

namespace illum {

namespace {
// VIEW_* in debug_view.frag.
int shaderView(View v) {
  switch (v) {
    case View::Albedo: return 0;
    case View::Normal: return 1;
    case View::Depth: return 2;
    case View::Position: return 3;
    case View::Material: return 4;
    default: return 5;  // light count
  }
}
}  // namespace

void DebugViewPass::execute(const FrameContext& frame) {
  gl::DebugGroup group("DebugViewPass");
  frame.targets.ldrFbo.bind();
  gl::RenderState{}.apply();
  frame.bindGBuffer();
  frame.targets.hdr.bind(8);
  const auto& program = frame.shaders.program("fullscreen.vert", "debug_view.frag");
  program.use();
  program.set("uView", shaderView(frame.settings.view));
  program.set("uDepthRange", frame.depthRange);
  program.set("uExtent", frame.extent);
  program.set("uMaxCount", static_cast<float>(std::max(frame.lights.size(), 1)));
  frame.drawFullscreen();
}

}  // namespace illum
