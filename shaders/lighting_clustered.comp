#extension GL_ARB_shader_ballot : require
#extension GL_ARB_gpu_shader_int64 : require
// deferred-clustered: a compute work group per TILE_SIZE square tile; each pixel shades the lights
// of its cluster, the LightBinPass bin of its screen tile and view-depth slice. The invocations of
// a subgroup walk the clusters they hold one at a time, together (almost always just one).
#include "common/frame.glsl"
#include "common/gbuffer.glsl"
#include "common/light_bins.glsl"
#include "common/light_batch.glsl"

layout(local_size_x = TILE_SIZE, local_size_y = TILE_SIZE) in;
layout(HDR_IMAGE_FORMAT, binding = IMAGE_HDR) uniform writeonly image2D uHdr;

uniform int uDirectionalCount;  // lights[0, uDirectionalCount) reach every pixel (LightList)
uniform int uLightCount;
uniform vec3 uBackground;  // where no geometry is

uint clusterOf(ivec2 texel, float distance) {
  uvec2 tile = uvec2(texel) / uint(BIN_TILE);
  return (tile.y * binColumns() + tile.x) * uint(BIN_SLICES) + sliceOf(distance);
}

BinList clusterList(uint cluster) {
  uint tile = cluster / uint(BIN_SLICES);
  return binList(uvec2(tile % binColumns(), tile / binColumns()),
                 cluster % uint(BIN_SLICES), uDirectionalCount, uLightCount);
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  // Every invocation runs to the end, those outside the image or the geometry too: the subgroup
  // broadcasts read from every lane.
  bool inside = all(lessThan(pixel, ivec2(uSize)));
  ivec2 texel = min(pixel, ivec2(uSize) - 1);
  bool geometry = inside && hasGeometry(texel);
  Surface s = readGBuffer(texel);
  uint cluster = clusterOf(texel, -s.p.z);

  vec3 radiance = unlistedRadiance(s, uDirectionalCount);
  float lit = 0.0, listed = 0.0;
  bool done = !geometry;
  for (uint64_t waiting = ballotARB(!done); waiting != 0ul; waiting = ballotARB(!done)) {
    // The cluster of the first invocation still waiting, walked by all; it counts where it is theirs.
    uvec2 bits = unpackUint2x32(waiting);
    uint walked = readInvocationARB(cluster, uint(bits.x != 0u ? findLSB(bits.x) : 32 + findLSB(bits.y)));
    bool mine = cluster == walked;
    BinList list = clusterList(walked);
    for (uint first = 0u; first < list.count; first += gl_SubGroupSizeARB) {
      uint index = min(first + gl_SubGroupInvocationARB, list.count - 1u);
      GpuLight light = lights[binLight(list, index, uDirectionalCount)];
      shadeBatch(s, light, min(gl_SubGroupSizeARB, list.count - first), mine, radiance, lit);
    }
    if (mine) listed = float(list.count);
    done = done || mine;
  }
#ifdef LIGHT_COUNT
  // Pairs listed (directional lights included) and pairs the light reaches.
  radiance = vec3(float(uDirectionalCount) + listed, float(uDirectionalCount) + lit, 0.0);
#endif
  if (inside) imageStore(uHdr, pixel, geometry ? vec4(radiance, 1.0) : vec4(uBackground, 0.0));
}
