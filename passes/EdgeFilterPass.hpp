#pragma once
#include "frame/FrameContext.hpp"
#include "gl/Texture.hpp"

#include <optional>

namespace illum {

// A post-process anti-aliasing filter (--edge-filter fxaa): finds edges in the tone-mapped image
// by their contrast and blends each edge pixel with its neighbour across the edge, a pass over the
// output instead of K x K the shading (docs/lighting.md, "Output"; its error against supersampling
// is measured by `illum bench --edge-filters`): ldr -> ldr.filtered.
class EdgeFilterPass : public Pass {
public:
  const char* name() const override { return "EdgeFilterPass"; }
  void declare(const FrameSetup& setup, PassBuilder& io) const override;
  void execute(const FrameContext& frame) override;

private:
  std::optional<gl::Sampler> bilinear_;  // made at the first frame, inside the context
};

}  // namespace illum
