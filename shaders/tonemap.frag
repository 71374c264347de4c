// HDR radiance -> 8-bit sRGB: exposure, then the tone map, then the sRGB transfer function. It also
// leaves the HDR target finite (what `-o x.exr` saves): a sum of lights beyond the format's largest value
// overflows to +Inf in a half-float target, and is saturated to that value here. NaN cannot arise from
// the shaders (every normalize and pow is guarded); should one appear, it becomes 0.
#include "shared/bindings.h"

layout(HDR_IMAGE_FORMAT, binding = IMAGE_HDR) uniform image2D uHdr;

uniform float uHdrMax;
uniform float uExposure;
uniform int uOperator;  // 0 clamp, 1 reinhard, 2 aces (Narkowicz's fit)

layout(location = 0) out vec4 outColor;

vec3 toneMap(vec3 x) {
  if (uOperator == 1) return x / (1.0 + x);
  if (uOperator == 2) return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
  return clamp(x, 0.0, 1.0);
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
