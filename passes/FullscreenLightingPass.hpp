#pragma once
#include "frame/FrameContext.hpp"

namespace illum {

// gbuffer + lights -> hdr with --lighting fullscreen: one fullscreen pass, every light at every
// pixel.
class FullscreenLightingPass : public Pass {
public:
  const char* name() const override { return "FullscreenLightingPass"; }
  void declare(const FrameSetup& setup, PassBuilder& io) const override;
  void execute(const FrameContext& frame) override;
};

}  // namespace illum
