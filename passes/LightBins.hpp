#pragma once
#include "frame/FrameContext.hpp"

#include <string>
#include <vector>

namespace illum {

// The shape of the light lists LightBinPass makes and a lighting pass reads: screen tiles of `tile`
// pixels, each cut into `slices` view-depth slices (exponential between the near plane and the
// scene's far side). A tile's lists lie packed in its region, `capacity` light indices for all its
// slices (shaders/common/light_bins.glsl); a tile whose lists would not fit is full: its readers
// shade every light there, slower, never wrong.
struct LightBins {
  int tile, slices, capacity;

  int columns(int width) const { return (width + tile - 1) / tile; }
  int rows(int height) const { return (height + tile - 1) / tile; }
  std::size_t bytes(int width, int height) const;
  std::vector<std::string> defines() const;  // BIN_TILE, BIN_SLICES, BIN_CAPACITY
  // Binds the bins at BINDING_LIGHT_BINS and sets what both sides must agree on: the slicing depth
  // range (uBinDepth) and the screen's tiles (uSize, uTanHalfFov:
  // shaders/common/screen_tiles.glsl).
  void bind(const FrameContext& frame, const class gl::Program& program) const;
};

// deferred-tiled: coarse 2D lists (no slices) that each tile's compute group refines by its depth.
inline constexpr LightBins kTileBins{64, 1, 1024};
// deferred-clustered: 3D clusters read per pixel, no depth bounds needed.
inline constexpr LightBins kClusterBins{32, 16, 4096};

}  // namespace illum
