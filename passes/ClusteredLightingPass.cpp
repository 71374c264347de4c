#include "passes/ClusteredLightingPass.hpp"

#include "passes/DeferredLighting.hpp"

namespace illum {

void ClusteredLightingPass::declare(const FrameSetup& setup, PassBuilder& io) const {
  declareDeferredLighting(setup, io);
  io.read(resource::kLightBins);
}

void ClusteredLightingPass::execute(const FrameContext& frame) {
  dispatchComputeLighting(frame, "lighting_clustered.comp", kClusterBins);
}

}  // namespace illum
