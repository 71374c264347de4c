#include "passes/ClusteredLightingPass.hpp"

#include "passes/DeferredLighting.hpp"

namespace illum {

void ClusteredLightingPass::declare(const FrameSetup& setup, PassBuilder& io) const {
  declareDeferredLighting(setup, io);
  io.read(resource::kLightBins);
  io.read(resource::kLightBinShape);
}

void ClusteredLightingPass::execute(const FrameContext& frame) {
  dispatchComputeLighting(frame, "lighting_clustered.comp",
                          frame.data<LightBins>(resource::kLightBinShape));
}

}  // namespace illum
