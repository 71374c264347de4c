#extension GL_ARB_shader_ballot : require
// deferred-tiled: a compute work group per TILE_SIZE square tile, split into four SUBTILE squares.
// Each sub-tile's depth bounds and pixel corners give a view-space box; every point or spot light
// of the tile's coarse bin (LightBinPass) whose sphere (centre, range) touches it joins the
// sub-tile's list; each pixel is then shaded once from its sub-tile's list. Directional lights
// (LightList puts them first) light every pixel.
#include "common/frame.glsl"
#include "common/gbuffer.glsl"
#include "common/light_bins.glsl"
#include "common/light_batch.glsl"

#define SUBTILE (TILE_SIZE / 2)
#define SUBTILE_PIXELS (SUBTILE * SUBTILE)
#define MAX_SUBTILE_LIGHTS 1024

layout(local_size_x = TILE_SIZE * TILE_SIZE) in;
layout(HDR_IMAGE_FORMAT, binding = IMAGE_HDR) uniform writeonly image2D uHdr;

uniform int uDirectionalCount;  // lights[0, uDirectionalCount) reach every pixel (LightList)
uniform int uLightCount;
uniform vec3 uBackground;  // where no geometry is

// Per sub-tile: the nearest and farthest view distance (float bits: ordered for >= 0), the list.
shared uint sNear[4], sFar[4];
shared uint sCount[4];
shared uint sLights[4][MAX_SUBTILE_LIGHTS];

// Invocations run sub-tile by sub-tile, each sub-tile row by row: a subgroup (up to SUBTILE_PIXELS
// invocations on every GPU and on llvmpipe) then lies inside one sub-tile and walks one list.
uint subtileOf(uint invocation) { return invocation / uint(SUBTILE_PIXELS); }

ivec2 subtileOrigin(uint subtile) {
  return ivec2(gl_WorkGroupID.xy) * TILE_SIZE + ivec2(subtile % 2u, subtile / 2u) * SUBTILE;
}

ivec2 pixelOf(uint invocation) {
  uint i = invocation % uint(SUBTILE_PIXELS);
  return subtileOrigin(subtileOf(invocation)) + ivec2(i % uint(SUBTILE), i / uint(SUBTILE));
}

// A sub-tile's slice of the view frustum between its nearest and farthest surface, bounded twice:
// by its box (tight in depth) and by its four side planes (tight across: the box of a slice deep in
// view is as wide as its far end all along).
struct Bounds {
  vec3 lo, hi;
  vec3 planes[4];  // through the eye, normals pointing in
};

Bounds subtileBounds(uint subtile) {
  float near = uintBitsToFloat(sNear[subtile]), far = uintBitsToFloat(sFar[subtile]);
  vec2 lo = vec2(subtileOrigin(subtile)), hi = lo + vec2(SUBTILE);
  vec3 rays[4];
  cornerRays(lo, hi, rays);
  Bounds b;
  sidePlanes(rays, b.planes);
  b.lo = vec3(3.0e38), b.hi = vec3(-3.0e38);
  for (int k = 0; k < 4; ++k) {
    b.lo = min(b.lo, min(rays[k] * near, rays[k] * far));
    b.hi = max(b.hi, max(rays[k] * near, rays[k] * far));
  }
  return b;
}

bool touches(vec4 sphere, Bounds b) {
  vec3 d = sphere.xyz - clamp(sphere.xyz, b.lo, b.hi);
  return dot(d, d) <= sphere.w * sphere.w && withinPlanes(sphere, b.planes);
}

void main() {
  uint invocation = gl_LocalInvocationIndex, subtile = subtileOf(invocation);
  ivec2 pixel = pixelOf(invocation);
  // Every invocation runs to the end, those outside the image or the geometry too: the subgroup
  // broadcasts below read from every lane.
  bool inside = all(lessThan(pixel, ivec2(uSize)));
  ivec2 texel = min(pixel, ivec2(uSize) - 1);
  bool geometry = inside && hasGeometry(texel);
  Surface s = readGBuffer(texel);
  if (invocation < 4u) {
    sNear[invocation] = floatBitsToUint(3.0e38);
    sFar[invocation] = 0u;
    sCount[invocation] = 0u;
  }
  barrier();
  if (geometry) {
    atomicMin(sNear[subtile], floatBitsToUint(-s.p.z));
    atomicMax(sFar[subtile], floatBitsToUint(-s.p.z));
  }
  barrier();

  Bounds bounds[4];
  for (uint t = 0u; t < 4u; ++t) bounds[t] = subtileBounds(t);
  // The candidates: the coarse bin's lights, or all of them where it is full.
  BinList candidates = binList(gl_WorkGroupID.xy * uint(TILE_SIZE) / uint(BIN_TILE), 0u,
                               uDirectionalCount, uLightCount);
  for (uint k = invocation; k < candidates.count; k += uint(TILE_SIZE * TILE_SIZE)) {
    uint i = binLight(candidates, k, uDirectionalCount);
    vec4 sphere = lights[i].positionRange;
    for (uint t = 0u; t < 4u; ++t) {
      if (sFar[t] == 0u || !touches(sphere, bounds[t])) continue;
      // A full list keeps counting: its sub-tile then shades every light, slower, never wrong.
      uint slot = atomicAdd(sCount[t], 1u);
      if (slot < uint(MAX_SUBTILE_LIGHTS)) sLights[t][slot] = i;
    }
  }
  barrier();

  vec3 radiance = unlistedRadiance(s, uDirectionalCount);
  float lit = 0.0;
  bool overflow = sCount[subtile] > uint(MAX_SUBTILE_LIGHTS);
  uint count = overflow ? uint(uLightCount - uDirectionalCount) : sCount[subtile];
  for (uint first = 0u; first < count; first += gl_SubGroupSizeARB) {
    uint index = min(first + gl_SubGroupInvocationARB, count - 1u);
    GpuLight mine = lights[overflow ? uint(uDirectionalCount) + index : sLights[subtile][index]];
    shadeBatch(s, mine, min(gl_SubGroupSizeARB, count - first), true, radiance, lit);
  }
#ifdef LIGHT_COUNT
  // Pairs listed (directional lights included) and pairs the light reaches.
  radiance = vec3(float(uDirectionalCount + int(count)), float(uDirectionalCount) + lit, 0.0);
#endif
  if (inside) imageStore(uHdr, pixel, geometry ? vec4(radiance, 1.0) : vec4(uBackground, 0.0));
}
