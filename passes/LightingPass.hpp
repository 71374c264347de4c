#pragma once
#include "render/FrameContext.hpp"
#include "render/VolumeMeshes.hpp"

namespace illum {

// gbuffer -> hdr: emissive + ambient once, then one additive draw per light, bounded by its volume:
// a fullscreen triangle per directional light, instanced spheres (point) and cones (spot).
// Volumes are drawn by their back faces with the depth test GREATER against the G-buffer depth (writes
// off, depth clamp on): a pixel is shaded when its surface lies in front of the volume's far side, which
// stays right with the camera inside a volume, and skips the background.
class LightingPass {
public:
  LightingPass();
  void execute(const FrameContext& frame);

private:
  GpuVolume sphere_, cone_;
};

}  // namespace illum
