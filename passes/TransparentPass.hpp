#pragma once
#include "passes/LightBins.hpp"

namespace illum {

// Blended surfaces (alphaMode BLEND), after every opaque surface is lit: the blend queue drawn
// back to front (GpuScene sorts it) over the HDR target, tested against the opaque depth without
// writing it, each fragment shaded by the full local model and composited premultiplied (docs/
// lighting.md, "Transparency"). Where the frame binned its lights (tiled and clustered: it reads
// lightBins if present), a fragment shades only its bin's list, so hundreds of lights stay cheap.
// In a frame only where the scene has a blended draw.
class TransparentPass : public Pass {
public:
  const char* name() const override { return "TransparentPass"; }
  void declare(const FrameSetup& setup, PassBuilder& io) const override;
  void execute(const FrameContext& frame) override;
};

}  // namespace illum
