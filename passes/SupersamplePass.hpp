#pragma once
#include "frame/FrameContext.hpp"

namespace illum {

// K x K supersampling's resolve (--supersample K): the frame runs at K times the output's size,
// and each output pixel is the mean of the linear radiance of its K x K sub-pixels, before
// exposure and the tone map (docs/lighting.md, "Output"): hdr -> hdr.resolved, 1/K of the frame.
class SupersamplePass : public Pass {
public:
  const char* name() const override { return "SupersamplePass"; }
  void declare(const FrameSetup& setup, PassBuilder& io) const override;
  void execute(const FrameContext& frame) override;
};

}  // namespace illum
