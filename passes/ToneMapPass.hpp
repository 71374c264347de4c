#pragma once
#include "render/FrameContext.hpp"

namespace illum {

// hdr -> ldr: exposure, tone map (clamp, reinhard, aces), sRGB; NaN and Inf never pass.
class ToneMapPass {
public:
  void execute(const FrameContext& frame);
};

}  // namespace illum
