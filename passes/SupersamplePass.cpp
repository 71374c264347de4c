#include "passes/SupersamplePass.hpp"

#include "shared/bindings.h"

namespace illum {

void SupersamplePass::declare(const FrameSetup& setup, PassBuilder& io) const {
  io.read(resource::kHdr);
  io.createTexture(resource::kHdrResolved, setup.settings.hdrFormat,
                   Extent::fraction(1.0 / setup.settings.supersample));
}

void SupersamplePass::execute(const FrameContext& frame) {
  frame.target({resource::kHdrResolved}).bind();
  frame.texture(resource::kHdr).bind(UNIT_HDR);
  const auto& program = frame.shaders.program("fullscreen.vert", "supersample.frag");
  program.use();
  program.set("uFactor", frame.settings.supersample);
  frame.drawFullscreen();
}

}  // namespace illum
