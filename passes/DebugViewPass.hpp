#pragma once
#include "frame/FrameContext.hpp"
#include "gl/Texture.hpp"

#include <optional>

namespace illum {

// gbuffer (| hdr | shadow maps) -> ldr: one G-buffer channel as colours, in the light-count view
// the HDR target's count of lights per pixel as a heat map, and in the shadow views the maps.
class DebugViewPass : public Pass {
public:
  const char* name() const override { return "DebugViewPass"; }
  void declare(const FrameSetup& setup, PassBuilder& io) const override;
  void execute(const FrameContext& frame) override;

private:
  std::optional<gl::Sampler> texels_;  // the shadow-maps view's: depths, not compared
};

// Draws `view` of the bound G-buffer into the bound target's viewport, whose corner is `origin`,
// reading `scale` G-buffer pixels per target pixel (ThumbnailPass shares it).
void drawChannelView(const FrameContext& frame, View view, glm::vec2 origin, float scale);

}  // namespace illum
