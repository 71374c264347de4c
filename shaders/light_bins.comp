// LightBinPass: one compute group per BIN_TILE screen tile. Every point or spot light whose sphere
// is on the inner side of the tile's four side planes joins the bins of the depth slices its sphere
// spans. Two steps, so the tile's lists lie packed in its region: the lights that join are counted
// per slice, then written at each slice's offset.
#include "common/frame.glsl"
#include "common/light_bins.glsl"

#define MAX_JOINING 4096

layout(local_size_x = 256) in;

uniform int uDirectionalCount;  // lights[0, uDirectionalCount) reach every pixel (LightList): no bin holds them
uniform int uLightCount;

shared uint sJoining[MAX_JOINING];  // light index | first slice << 16 | last slice << 24
shared uint sJoined;
shared uint sCount[BIN_SLICES], sOffset[BIN_SLICES], sCursor[BIN_SLICES];

void main() {
  uvec2 tile = gl_WorkGroupID.xy;
  uint region = binRegion(tile);
  if (gl_LocalInvocationIndex == 0u) sJoined = 0u;
  for (uint s = gl_LocalInvocationIndex; s < uint(BIN_SLICES); s += gl_WorkGroupSize.x)
    sCount[s] = 0u, sCursor[s] = 0u;
  barrier();

  vec2 lo = vec2(tile * uint(BIN_TILE));
  vec3 rays[4], planes[4];
  cornerRays(lo, min(lo + vec2(BIN_TILE), uSize), rays);
  sidePlanes(rays, planes);

  for (uint i = uint(uDirectionalCount) + gl_LocalInvocationIndex; i < uint(uLightCount);
       i += gl_WorkGroupSize.x) {
    vec4 sphere = lights[i].positionRange;
    // Not wholly behind the eye, and inside the tile's planes.
    if (-sphere.z + sphere.w <= 0.0 || !withinPlanes(sphere, planes)) continue;
    uint first = sliceOf(-sphere.z - sphere.w), last = sliceOf(-sphere.z + sphere.w);
    uint slot = atomicAdd(sJoined, 1u);
    if (slot < uint(MAX_JOINING)) sJoining[slot] = i | first << 16 | last << 24;
    for (uint s = first; s <= last; ++s) atomicAdd(sCount[s], 1u);
  }
  barrier();

  if (gl_LocalInvocationIndex == 0u) {
    uint total = 0u;
    for (uint s = 0u; s < uint(BIN_SLICES); ++s) sOffset[s] = total, total += sCount[s];
    bool full = sJoined > uint(MAX_JOINING) || total > uint(BIN_CAPACITY);
    for (uint s = 0u; s < uint(BIN_SLICES); ++s) {
      lightBins[region + s] = full ? BIN_FULL : sCount[s];
      lightBins[region + uint(BIN_SLICES) + s] = sOffset[s];
    }
    if (full) sJoined = 0u;  // nothing to write
  }
  barrier();

  uint indices = region + uint(2 * BIN_SLICES);
  for (uint j = gl_LocalInvocationIndex; j < min(sJoined, uint(MAX_JOINING)); j += gl_WorkGroupSize.x) {
    uint entry = sJoining[j], i = entry & 0xffffu;
    for (uint s = (entry >> 16) & 0xffu; s <= entry >> 24; ++s)
      lightBins[indices + sOffset[s] + atomicAdd(sCursor[s], 1u)] = i;
  }
}
