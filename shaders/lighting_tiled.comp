// deferred-tiled: a compute pass per 16x16 tile. The tile's depth bounds and pixel corners give a
// view-space box; every light whose sphere (centre, range) touches it joins the tile's list; each pixel
// is then shaded once from that list. Directional lights join every tile.
#include "common/frame.glsl"
#include "common/gbuffer.glsl"

#define MAX_TILE_LIGHTS 1024

layout(local_size_x = TILE_SIZE, local_size_y = TILE_SIZE) in;
layout(HDR_IMAGE_FORMAT, binding = IMAGE_HDR) uniform writeonly image2D uHdr;

uniform int uLightCount;
uniform vec2 uTanHalfFov;  // tan(fov / 2) horizontally and vertically: view rays from pixel positions
uniform vec2 uSize;
uniform vec3 uBackground;  // where no geometry is

shared uint sNear, sFar;   // the tile's nearest and farthest view distance (float bits: ordered for >= 0)
shared uint sCount;
shared uint sLights[MAX_TILE_LIGHTS];
shared bool sOverflow;

vec3 viewRay(vec2 pixel) {  // through a pixel corner, to depth 1 along -z
  vec2 ndc = pixel / uSize * 2.0 - 1.0;
  return vec3(ndc * uTanHalfFov, -1.0);
}

bool touches(GpuLight light, vec3 boxMin, vec3 boxMax) {
  if (int(light.directionType.w) == LIGHT_DIRECTIONAL) return true;
  vec3 c = light.positionRange.xyz;
  vec3 nearest = clamp(c, boxMin, boxMax);
  vec3 d = c - nearest;
  return dot(d, d) <= light.positionRange.w * light.positionRange.w;
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  bool inside = all(lessThan(pixel, ivec2(uSize)));
  bool geometry = inside && hasGeometry(pixel);
  vec3 p = geometry ? readPosition(pixel) : vec3(0.0);
  if (gl_LocalInvocationIndex == 0u) {
    sNear = floatBitsToUint(3.0e38);
    sFar = 0u;
    sCount = 0u;
    sOverflow = false;
  }
  barrier();
  if (geometry) {
    atomicMin(sNear, floatBitsToUint(-p.z));
    atomicMax(sFar, floatBitsToUint(-p.z));
  }
  barrier();

  float near = uintBitsToFloat(sNear), far = uintBitsToFloat(sFar);
  if (far > 0.0) {
    // The box around the tile's slice of the view frustum between its nearest and farthest surface.
    vec2 lo = vec2(gl_WorkGroupID.xy * uint(TILE_SIZE)), hi = lo + vec2(TILE_SIZE);
    vec3 boxMin = vec3(3.0e38), boxMax = vec3(-3.0e38);
    for (int k = 0; k < 4; ++k) {
      vec3 ray = viewRay(vec2(k % 2 == 0 ? lo.x : hi.x, k < 2 ? lo.y : hi.y));
      boxMin = min(boxMin, min(ray * near, ray * far));
      boxMax = max(boxMax, max(ray * near, ray * far));
    }
    for (uint i = gl_LocalInvocationIndex; i < uint(uLightCount); i += uint(TILE_SIZE * TILE_SIZE)) {
      if (!touches(lights[i], boxMin, boxMax)) continue;
      uint slot = atomicAdd(sCount, 1u);
      if (slot < uint(MAX_TILE_LIGHTS)) sLights[slot] = i;
      else sOverflow = true;
    }
  }
  barrier();
  if (!inside) return;
  if (!geometry) {
    imageStore(uHdr, pixel, vec4(uBackground, 0.0));
    return;
  }

  Surface s = readGBuffer(pixel);
  vec3 radiance = frame.terms.x * s.emissive + frame.terms.y * s.ka * frame.ambient.rgb;
  // A tile with more lights than its list holds shades them all: slower, never wrong.
  uint count = sOverflow ? uint(uLightCount) : sCount;
  for (uint k = 0u; k < count; ++k) {
    Incident light = incident(lights[sOverflow ? k : sLights[k]], s.p);
    if (all(equal(light.radiance, vec3(0.0)))) continue;  // the tile's box reaches further than the light
    Terms t = shade(s, light, frame.options.y != 0);
    radiance += frame.terms.z * t.diffuse + frame.terms.w * t.specular;
  }
#ifdef LIGHT_COUNT
  radiance = vec3(float(count));
#endif
  imageStore(uHdr, pixel, vec4(radiance, 1.0));
}
