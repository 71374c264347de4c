// ExposurePass, first dispatch: each work group sums the natural log of the luminance of its square
// of pixels, those at least EXPOSURE_DARKEST, and counts them.
#include "shared/bindings.h"

layout(local_size_x = EXPOSURE_GROUP, local_size_y = EXPOSURE_GROUP) in;
layout(binding = UNIT_HDR) uniform sampler2D uHdr;
layout(std430, binding = BINDING_EXPOSURE_PARTIALS) writeonly buffer Partials { vec2 partials[]; };

uniform float uHdrMax;  // the tone map saturates there, and so does the measurement

shared vec2 sSums[EXPOSURE_GROUP * EXPOSURE_GROUP];

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  vec2 mine = vec2(0.0);
  if (all(lessThan(p, textureSize(uHdr, 0)))) {
    vec3 c = texelFetch(uHdr, p, 0).rgb;
    c = clamp(mix(c, vec3(0.0), isnan(c)), 0.0, uHdrMax);
    float luminance = dot(c, vec3(0.2126, 0.7152, 0.0722));
    if (luminance >= EXPOSURE_DARKEST) mine = vec2(log(luminance), 1.0);
  }
  uint i = gl_LocalInvocationIndex;
  sSums[i] = mine;
  for (uint stride = uint(EXPOSURE_GROUP * EXPOSURE_GROUP) / 2u; stride > 0u; stride /= 2u) {
    barrier();
    if (i < stride) sSums[i] += sSums[i + stride];
  }
  if (i == 0u) partials[gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x] = sSums[0];
}
