#include "passes/EdgeFilterPass.hpp"

#include "shared/bindings.h"

namespace illum {

void EdgeFilterPass::declare(const FrameSetup& setup, PassBuilder& io) const {
  io.read(resource::kLdr);
  io.createTexture(resource::kLdrFiltered, GL_RGBA8,
                   Extent::fraction(1.0 / setup.settings.supersample));
}

void EdgeFilterPass::execute(const FrameContext& frame) {
  // FXAA reads between texels: the targets' own filtering is nearest
  if (!bilinear_)
    bilinear_.emplace(gl::SamplerDesc{GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE});
  frame.target({resource::kLdrFiltered}).bind();
  gl::RenderState{}.apply();
  frame.texture(resource::kLdr).bind(UNIT_LDR);
  bilinear_->bind(UNIT_LDR);
  frame.shaders.program("fullscreen.vert", "fxaa.frag").use();
  frame.drawFullscreen();
  glBindSampler(UNIT_LDR, 0);
}

}  // namespace illum
