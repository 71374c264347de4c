#pragma once
#include "render/FrameContext.hpp"

namespace illum {

// gbuffer -> hdr with --lighting fullscreen: one fullscreen pass, every light at every pixel.
class FullscreenLightingPass {
public:
  void execute(const FrameContext& frame);
};

}  // namespace illum
