// LightBinPass: one compute group per BIN_TILE screen tile. Every point or spot light whose sphere
// is on the inner side of the tile's four side planes joins the bins of the depth slices its
// sphere spans.
#include "common/frame.glsl"
#include "common/light_bins.glsl"

layout(local_size_x = 256) in;

uniform int uDirectionalCount;  // lights[0, uDirectionalCount) are directional: no bin holds them
uniform int uLightCount;
uniform vec2 uTanHalfFov;
uniform vec2 uSize;

vec3 viewRay(vec2 pixel) {  // through a pixel corner, to depth 1 along -z
  vec2 ndc = pixel / uSize * 2.0 - 1.0;
  return vec3(ndc * uTanHalfFov, -1.0);
}

void main() {
  uvec2 tile = gl_WorkGroupID.xy;
  for (uint s = gl_LocalInvocationIndex; s < uint(BIN_SLICES); s += gl_WorkGroupSize.x)
    lightBins[binOffset(tile, s)] = 0u;
  memoryBarrierBuffer();
  barrier();

  // The side planes through the eye and two corner rays, normals pointing into the tile.
  vec2 lo = vec2(tile * uint(BIN_TILE)), hi = min(lo + vec2(BIN_TILE), uSize);
  vec3 corners[4] = vec3[4](viewRay(lo), viewRay(vec2(hi.x, lo.y)), viewRay(hi), viewRay(vec2(lo.x, hi.y)));
  vec3 centre = viewRay((lo + hi) * 0.5);
  vec3 planes[4];
  for (int k = 0; k < 4; ++k) {
    vec3 n = normalize(cross(corners[k], corners[(k + 1) % 4]));
    planes[k] = dot(n, centre) < 0.0 ? -n : n;
  }

  for (uint i = uint(uDirectionalCount) + gl_LocalInvocationIndex; i < uint(uLightCount);
       i += gl_WorkGroupSize.x) {
    vec4 sphere = lights[i].positionRange;
    bool inside = -sphere.z + sphere.w > 0.0;  // not wholly behind the eye
    for (int k = 0; k < 4; ++k) inside = inside && dot(planes[k], sphere.xyz) >= -sphere.w;
    if (!inside) continue;
    for (uint s = sliceOf(-sphere.z - sphere.w), last = sliceOf(-sphere.z + sphere.w); s <= last;
         ++s) {
      uint bin = binOffset(tile, s);
      uint slot = atomicAdd(lightBins[bin], 1u);
      if (slot < uint(BIN_CAPACITY)) lightBins[bin + 1u + slot] = i;
    }
  }
}
