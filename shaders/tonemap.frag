// HDR radiance -> 8-bit sRGB: exposure, then the tone map, then the sRGB transfer function. It also
// leaves the HDR target finite (what `-o x.exr` saves): a sum of lights beyond the format's largest value
// overflows to +Inf in a half-float target, and is saturated to that value here. NaN cannot arise from
// the shaders (every normalize and pow is guarded); should one appear, it becomes 0.
#include "shared/bindings.h"

layout(HDR_IMAGE_FORMAT, binding = IMAGE_HDR) uniform image2D uHdr;

uniform float uHdrMax;
#ifdef AUTO_EXPOSURE
layout(std430, binding = BINDING_EXPOSURE) readonly buffer Exposure { float uExposure; };
#else
uniform float uExposure;
#endif
// TONE_MAP (ToneMapPass): 0 clamp, 1 reinhard, 2 aces (Narkowicz's fit), 3 Khronos PBR Neutral

layout(location = 0) out vec4 outColor;

// Khronos PBR Neutral (2024): colours below 0.76 pass unchanged but for a small offset of the
// darkest channel; brighter ones compress toward 1 and desaturate. engine/shading/ToneMap.hpp is
// the same in double.
vec3 pbrNeutral(vec3 c) {
  const float start = 0.8 - 0.04, desaturation = 0.15;
  float x = min(c.r, min(c.g, c.b));
  c -= x < 0.08 ? x - 6.25 * x * x : 0.04;
  float peak = max(c.r, max(c.g, c.b));
  if (peak < start) return c;
  const float d = 1.0 - start;
  float newPeak = 1.0 - d * d / (peak + d - start);
  c *= newPeak / peak;
  float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
  return mix(c, vec3(newPeak), g);
}

vec3 toneMap(vec3 x) {
#if TONE_MAP == 3
  return pbrNeutral(x);
#elif TONE_MAP == 1
  return x / (1.0 + x);
#elif TONE_MAP == 2
  return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
#else
  return clamp(x, 0.0, 1.0);
#endif
}

vec3 srgbEncode(vec3 c) {
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, greaterThan(c, vec3(0.0031308)));
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 stored = imageLoad(uHdr, pixel);
  vec3 radiance = clamp(mix(stored.rgb, vec3(0.0), isnan(stored.rgb)), 0.0, uHdrMax);
  if (any(notEqual(radiance, stored.rgb))) imageStore(uHdr, pixel, vec4(radiance, stored.a));
  outColor = vec4(srgbEncode(toneMap(uExposure * radiance)), 1.0);
}
