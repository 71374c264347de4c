#pragma once
#include "frame/FrameContext.hpp"

namespace illum {

// gbuffer (| hdr) -> ldr: one G-buffer channel as colours, or, in the light-count view, the HDR
// target's count of lights per pixel as a heat map.
class DebugViewPass : public Pass {
public:
  const char* name() const override { return "DebugViewPass"; }
  void declare(const FrameSetup& setup, PassBuilder& io) const override;
  void execute(const FrameContext& frame) override;
};

}  // namespace illum
