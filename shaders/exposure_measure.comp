// ExposurePass, second dispatch: one work group sums the partial sums, and sets the exposure that
// brings their log-average luminance to the key, moved toward from the last frame's in log space
// (a share uAdaptation of the way; 1 where there is no last frame).
#include "shared/bindings.h"

layout(local_size_x = 256) in;
layout(std430, binding = BINDING_EXPOSURE_PARTIALS) readonly buffer Partials { vec2 partials[]; };
layout(std430, binding = BINDING_EXPOSURE) buffer Exposure {
  float exposure;  // 0 in a new buffer: no last frame
  float logAverage;
  float counted;
};

uniform int uPartials;
uniform float uKey;
uniform float uAdaptation;

shared vec2 sSums[256];

// the exposures --exposure accepts, less its 0
const float kLeast = 1.0 / 65536.0, kMost = 1e6;

void main() {
  uint i = gl_LocalInvocationIndex;
  vec2 mine = vec2(0.0);
  for (int k = int(i); k < uPartials; k += 256) mine += partials[k];
  sSums[i] = mine;
  for (uint stride = 128u; stride > 0u; stride /= 2u) {
    barrier();
    if (i < stride) sSums[i] += sSums[i + stride];
  }
  if (i != 0u) return;
  vec2 total = sSums[0];
  // no lit pixel: nothing to expose for
  float average = total.y > 0.0 ? total.x / total.y : log(uKey);
  float target = clamp(uKey * exp(-average), kLeast, kMost);
  float previous = exposure;
  bool adapts = previous >= kLeast && previous <= kMost && uAdaptation < 1.0;
  exposure = adapts ? exp(mix(log(previous), log(target), uAdaptation)) : target;
  logAverage = average;
  counted = total.y;
}
