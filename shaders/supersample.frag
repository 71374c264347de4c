// K x K supersampling's resolve (SupersamplePass): the mean of the linear radiance of the pixel's
// K x K sub-pixels, summed in fp32 (docs/lighting.md, "Output").
#include "shared/bindings.h"

layout(binding = UNIT_HDR) uniform sampler2D uSamples;
uniform int uFactor;

layout(location = 0) out vec4 outRadiance;

void main() {
  ivec2 first = ivec2(gl_FragCoord.xy) * uFactor;
  vec3 sum = vec3(0.0);
  for (int y = 0; y < uFactor; ++y)
    for (int x = 0; x < uFactor; ++x) sum += texelFetch(uSamples, first + ivec2(x, y), 0).rgb;
  outRadiance = vec4(sum / float(uFactor * uFactor), 1.0);
}
