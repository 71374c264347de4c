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

// Draws `view` of the bound G-buffer into the bound target's viewport, whose corner is `origin`,
// reading `scale` G-buffer pixels per target pixel (ThumbnailPass shares it).
void drawChannelView(const FrameContext& frame, View view, glm::vec2 origin, float scale);

}  // namespace illum
