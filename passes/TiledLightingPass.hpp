#pragma once
#include "frame/FrameContext.hpp"

namespace illum {

// gbuffer + lights -> hdr with --lighting tiled: a compute shader culls the lights per screen tile
// (TILE_SIZE pixels square, against the tile's depth bounds) and shades each pixel once from its
// list.
class TiledLightingPass : public Pass {
public:
  const char* name() const override { return "TiledLightingPass"; }
  void declare(const FrameSetup& setup, PassBuilder& io) const override;
  void execute(const FrameContext& frame) override;
};

}  // namespace illum
