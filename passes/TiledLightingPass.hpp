#pragma once
#include "render/FrameContext.hpp"

namespace illum {

// gbuffer -> hdr with --lighting tiled: a compute shader culls the lights per 16x16 tile (against the
// tile's depth bounds) and shades each pixel once from its tile's list.
class TiledLightingPass {
public:
  void execute(const FrameContext& frame);
};

}  // namespace illum
