#pragma once
#include "render/FrameContext.hpp"

namespace illum {

// gbuffer | hdr -> ldr: one G-buffer channel as colours, or the lights-per-pixel heat map.
class DebugViewPass {
public:
  void execute(const FrameContext& frame);
};

}  // namespace illum
