#pragma once
#include "frame/FrameContext.hpp"

namespace illum {

// gbuffer + lights + lightBins -> hdr with --lighting tiled: a compute shader culls the lights of
// each TILE_SIZE tile's coarse bin against the depth bounds of its four sub-tiles and shades each
// pixel once from its sub-tile's list.
class TiledLightingPass : public Pass {
public:
  const char* name() const override { return "TiledLightingPass"; }
  void declare(const FrameSetup& setup, PassBuilder& io) const override;
  void execute(const FrameContext& frame) override;
};

}  // namespace illum
