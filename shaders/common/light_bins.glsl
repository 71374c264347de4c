// The light bins of passes/LightBins.hpp: bin (column, row, slice) holds a count, then up to
// BIN_CAPACITY light indices. LightBinPass writes them, the tiled and clustered lighting read them.
layout(std430, binding = BINDING_LIGHT_BINS) buffer LightBinData { uint lightBins[]; };

uniform vec2 uBinDepth;  // the view distances the slices cut exponentially: near, far
uniform int uBinColumns;

uint binOffset(uvec2 tile, uint slice) {
  return ((tile.y * uint(uBinColumns) + tile.x) * uint(BIN_SLICES) + slice) * uint(BIN_CAPACITY + 1);
}

// The slice of a view distance; distances outside the range fall into the end slices.
uint sliceOf(float distance) {
  float t = log(max(distance, uBinDepth.x) / uBinDepth.x) / log(uBinDepth.y / uBinDepth.x);
  return uint(clamp(t * float(BIN_SLICES), 0.0, float(BIN_SLICES - 1)));
}
