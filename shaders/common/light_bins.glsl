// The light bins of passes/LightBins.hpp. Each screen tile owns a region: BIN_SLICES counts, then
// BIN_SLICES offsets, then its slices' light indices one after the other, BIN_CAPACITY in all.
// LightBinPass writes them, the tiled and clustered lighting read them. A tile whose lists would
// overflow its region is marked full: its readers shade every light there, slower, never wrong.
#include "common/screen_tiles.glsl"

layout(std430, binding = BINDING_LIGHT_BINS) buffer LightBinData { uint lightBins[]; };

uniform vec2 uBinDepth;  // the view distances the slices cut exponentially: near, far

uint binColumns() { return (uint(uSize.x) + uint(BIN_TILE) - 1u) / uint(BIN_TILE); }

#define BIN_FULL 0xffffffffu  // a count: the tile's lists did not fit

uint binRegion(uvec2 tile) {
  return (tile.y * binColumns() + tile.x) * uint(2 * BIN_SLICES + BIN_CAPACITY);
}

// The slice of a view distance; distances outside the range fall into the end slices.
uint sliceOf(float distance) {
  float t = log(max(distance, uBinDepth.x) / uBinDepth.x) / log(uBinDepth.y / uBinDepth.x);
  return uint(clamp(t * float(BIN_SLICES), 0.0, float(BIN_SLICES - 1)));
}

// One bin's list as a reader walks it: lights[index(k)] for k < count.
struct BinList {
  uint first;  // where its indices start in lightBins; unused when full
  uint count;
  bool full;
};

BinList binList(uvec2 tile, uint slice, int directionalCount, int lightCount) {
  uint region = binRegion(tile), count = lightBins[region + slice];
  if (count == BIN_FULL) return BinList(0u, uint(lightCount - directionalCount), true);
  return BinList(region + uint(2 * BIN_SLICES) + lightBins[region + uint(BIN_SLICES) + slice], count,
                 false);
}

uint binLight(BinList list, uint k, int directionalCount) {
  return list.full ? uint(directionalCount) + k : lightBins[list.first + k];
}
