#include "passes/TiledLightingPass.hpp"

#include "passes/DeferredLighting.hpp"
#include "shared/bindings.h"

namespace illum {

static_assert(kTileBins.tile % TILE_SIZE == 0 && kTileBins.slices == 1,
              "a tile reads the one coarse bin it lies in");

void TiledLightingPass::declare(const FrameSetup& setup, PassBuilder& io) const {
  declareDeferredLighting(setup, io);
  io.read(resource::kLightBins);
}

void TiledLightingPass::execute(const FrameContext& frame) {
  dispatchComputeLighting(frame, "lighting_tiled.comp", kTileBins, [&](const gl::Program& p) {
    // The projection's diagonal gives the half-angle tangents of a symmetric frustum.
    p.set("uTanHalfFov", glm::vec2(1.0f / frame.projection[0][0], 1.0f / frame.projection[1][1]));
  });
}

}  // namespace illum
