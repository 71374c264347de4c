#pragma once
#include "frame/FrameContext.hpp"
#include "gpu/VolumeMeshes.hpp"

#include <optional>

namespace illum {

// gbuffer + lights -> hdr: emissive + ambient once, then one additive draw per light, bounded by
// its volume: a fullscreen triangle per directional light, instanced spheres (point) and cones
// (spot). Volumes are drawn by their back faces with the depth test GREATER against the G-buffer
// depth (writes off, depth clamp on): a pixel is shaded when its surface lies in front of the
// volume's far side, which stays right with the camera inside a volume, and skips the background.
class LightingPass : public Pass {
public:
  const char* name() const override { return "LightingPass"; }
  void declare(const FrameSetup& setup, PassBuilder& io) const override;
  void execute(const FrameContext& frame) override;

private:
  std::optional<GpuVolume> sphere_, cone_;  // made on the first execute
};

}  // namespace illum
