#pragma once
#include "frame/FrameContext.hpp"

namespace illum {

// hdr -> ldr: exposure, tone map (clamp, reinhard, aces), sRGB; NaN and Inf never pass. It also
// writes back into the HDR target the values it saturated, so what `-o x.exr` saves is finite.
class ToneMapPass : public Pass {
public:
  const char* name() const override { return "ToneMapPass"; }
  void declare(const FrameSetup& setup, PassBuilder& io) const override;
  void execute(const FrameContext& frame) override;
};

}  // namespace illum
