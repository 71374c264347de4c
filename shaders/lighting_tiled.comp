// deferred-tiled: a compute work group per TILE_SIZE square tile, split into four SUBTILE squares.
// Each sub-tile's depth bounds and pixel corners give a view-space box; every point or spot light
// of the tile's coarse bin (LightBinPass) whose sphere (centre, range) touches it joins the
// sub-tile's list; each pixel is then shaded once from its sub-tile's list. Directional lights
// (LightList puts them first) light every pixel.
//
// Each invocation shades a 2 x 4 block of pixels: a light fetched from the list serves all eight.
// On llvmpipe a fetch is a gather, lane by lane, that cost as much as shading the pair it was
// fetched for; 4 pixels a fetch made the pass 2x faster, 8 a further 10%, 16 no more
// (docs/benchmarks.md, "The floor"). The pixels are variables p0..p7, not an array in a loop: Mesa
// leaves such a loop rolled, and the array then lives in memory (20% of the pass).
#include "common/frame.glsl"
#include "common/gbuffer.glsl"
#include "common/light_bins.glsl"
#include "common/light_terms.glsl"

#define BLOCK_W 2
#define BLOCK_H 4
#define EACH_PIXEL(X) X(0) X(1) X(2) X(3) X(4) X(5) X(6) X(7)
#define SUBTILE (TILE_SIZE / 2)
#define SUBTILE_BLOCKS ((SUBTILE / BLOCK_W) * (SUBTILE / BLOCK_H))
#define MAX_SUBTILE_LIGHTS 1024

layout(local_size_x = 4 * SUBTILE_BLOCKS) in;
layout(HDR_IMAGE_FORMAT, binding = IMAGE_HDR) uniform writeonly image2D uHdr;

uniform int uDirectionalCount;  // lights[0, uDirectionalCount) reach every pixel (LightList)
uniform int uLightCount;
uniform vec3 uBackground;  // where no geometry is

// Per sub-tile: the nearest and farthest view distance (float bits: ordered for >= 0), the list.
shared uint sNear[4], sFar[4];
shared uint sCount[4];
shared uint sLights[4][MAX_SUBTILE_LIGHTS];

// Invocations run sub-tile by sub-tile, each sub-tile block row by block row.
uint subtileOf(uint invocation) { return invocation / uint(SUBTILE_BLOCKS); }

ivec2 subtileOrigin(uint subtile) {
  return ivec2(gl_WorkGroupID.xy) * TILE_SIZE + ivec2(subtile % 2u, subtile / 2u) * SUBTILE;
}

// The top-left pixel of the invocation's block.
ivec2 blockOrigin(uint invocation) {
  uint b = invocation % uint(SUBTILE_BLOCKS), across = uint(SUBTILE / BLOCK_W);
  return subtileOrigin(subtileOf(invocation)) + ivec2(b % across, b / across) * ivec2(BLOCK_W, BLOCK_H);
}

// One pixel of a block, through the pass.
struct Pixel {
  ivec2 at;
  bool geometry;
  Surface s;
  vec3 radiance;
  float lit;  // pairs its lights reach (the light-count view)
};

Pixel readPixel(ivec2 at) {
  ivec2 texel = min(at, ivec2(uSize) - 1);
  Pixel px;
  px.at = at;
  px.geometry = all(lessThan(at, ivec2(uSize))) && hasGeometry(texel);
  px.s = readGBuffer(texel);
  px.radiance = unlistedRadiance(px.s, uDirectionalCount);
  px.lit = 0.0;
  return px;
}

// The view distance of the pixel's surface where it has one, for the sub-tile's depth bounds.
float nearOf(Pixel px) { return px.geometry ? -px.s.p.z : 3.0e38; }
float farOf(Pixel px) { return px.geometry ? -px.s.p.z : 0.0; }

void addLight(inout Pixel px, GpuLight light) {
  Incident l = incidentPunctual(light, px.s.p);
  px.radiance += weighted(lightTerms(px.s, l));
#ifdef LIGHT_COUNT
  if (reaches(l)) px.lit += 1.0;
#endif
}

void writePixel(Pixel px, uint listed) {
#ifdef LIGHT_COUNT
  // Pairs listed (directional lights included) and pairs the light reaches.
  px.radiance = vec3(float(uDirectionalCount + int(listed)), float(uDirectionalCount) + px.lit, 0.0);
#endif
  if (all(lessThan(px.at, ivec2(uSize))))
    imageStore(uHdr, px.at, px.geometry ? vec4(px.radiance, 1.0) : vec4(uBackground, 0.0));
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
  ivec2 origin = blockOrigin(invocation);
  float near = 3.0e38, far = 0.0;  // the block's
#define READ(j)                                                    \
  Pixel p##j = readPixel(origin + ivec2(j % BLOCK_W, j / BLOCK_W)); \
  near = min(near, nearOf(p##j));                                  \
  far = max(far, farOf(p##j));
  EACH_PIXEL(READ)
  if (invocation < 4u) {
    sNear[invocation] = floatBitsToUint(3.0e38);
    sFar[invocation] = 0u;
    sCount[invocation] = 0u;
  }
  barrier();
  if (far > 0.0) {
    atomicMin(sNear[subtile], floatBitsToUint(near));
    atomicMax(sFar[subtile], floatBitsToUint(far));
  }
  barrier();

  // Each sub-tile's invocations test the candidates against its bounds alone: the coarse bin's
  // lights, or all of them where it is full.
  BinList candidates = binList(gl_WorkGroupID.xy * uint(TILE_SIZE) / uint(BIN_TILE), 0u,
                               uDirectionalCount, uLightCount);
  if (sFar[subtile] != 0u) {
    Bounds bounds = subtileBounds(subtile);
    for (uint k = invocation % uint(SUBTILE_BLOCKS); k < candidates.count; k += uint(SUBTILE_BLOCKS)) {
      uint i = binLight(candidates, k, uDirectionalCount);
      if (!touches(lights[i].positionRange, bounds)) continue;
      // A full list keeps counting: its sub-tile then shades every light, slower, never wrong.
      uint slot = atomicAdd(sCount[subtile], 1u);
      if (slot < uint(MAX_SUBTILE_LIGHTS)) sLights[subtile][slot] = i;
    }
  }
  barrier();

  bool overflow = sCount[subtile] > uint(MAX_SUBTILE_LIGHTS);
  uint count = overflow ? uint(uLightCount - uDirectionalCount) : sCount[subtile];
  for (uint k = 0u; k < count; ++k) {
    GpuLight light = lights[overflow ? uint(uDirectionalCount) + k : sLights[subtile][k]];
#define ADD(j) addLight(p##j, light);
    EACH_PIXEL(ADD)
  }
#define WRITE(j) writePixel(p##j, count);
  EACH_PIXEL(WRITE)
}
