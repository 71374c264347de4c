#pragma once
#include "frame/FrameContext.hpp"

namespace illum {

// gbuffer + lights + lightBins -> hdr with --lighting clustered: each pixel shades the lights of
// its cluster (screen tile and view-depth slice, binned by LightBinPass without the G-buffer).
class ClusteredLightingPass : public Pass {
public:
  const char* name() const override { return "ClusteredLightingPass"; }
  void declare(const FrameSetup& setup, PassBuilder& io) const override;
  void execute(const FrameContext& frame) override;
};

}  // namespace illum
