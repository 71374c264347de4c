#include "passes/TiledLightingPass.hpp"

#include "passes/DeferredLighting.hpp"
#include "shared/bindings.h"

namespace illum {

static_assert(kTileBins.tile % TILE_SIZE == 0 && kTileBins.slices == 1,
              "a tile reads the one coarse bin it lies in");

void TiledLightingPass::declare(const FrameSetup& setup, PassBuilder& io) const {
  declareDeferredLighting(setup, io);
  io.read(resource::kLightBins);
  io.read(resource::kLightBinShape);
}

void TiledLightingPass::execute(const FrameContext& frame) {
  dispatchComputeLighting(frame, "lighting_tiled.comp",
                          frame.data<LightBins>(resource::kLightBinShape));
}

}  // namespace illum
