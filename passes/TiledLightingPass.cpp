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
  const LightBins& bins = frame.data<LightBins>(resource::kLightBinShape);
  // lighting_tiled.comp refines 2D bins by whole compute tiles
  if (bins.slices != 1 || bins.tile % TILE_SIZE != 0)
    throw std::logic_error("TiledLightingPass needs 2D light bins of whole tiles");
  dispatchComputeLighting(frame, "lighting_tiled.comp", bins);
}

}  // namespace illum
