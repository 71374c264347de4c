#pragma once
#include "frame/FrameContext.hpp"
#include "passes/LightBins.hpp"

namespace illum {

// What every deferred lighting pass shares. Reads the G-buffer (every channel of the layout and the
// depth) and the lights, creates the HDR target.
void declareDeferredLighting(const FrameSetup& setup, PassBuilder& io);
// Starts a lighting pass that draws: binds the HDR target (with the depth attached for the GREATER
// test, unless the layout reads the depth as a texture), clears it to the background, binds the
// G-buffer and the lights, and returns the render state. Depth GREATER against the G-buffer depth
// (a far-plane triangle, or a volume's back faces) reaches exactly the pixels with geometry inside
// the volume's depth span; without it the shaders skip the background themselves.
gl::RenderState beginDeferredLighting(const FrameContext& frame);
// Runs a compute lighting shader that reads light bins of the shape `bins` (TiledLightingPass,
// ClusteredLightingPass): one work group per TILE_SIZE tile, writing the HDR target as an image.
void dispatchComputeLighting(const FrameContext& frame, const std::string& shader,
                             const LightBins& bins);

}  // namespace illum
