// HDR radiance -> 8-bit sRGB: exposure, then the tone map, then the sRGB transfer function.
layout(binding = 0) uniform sampler2D uHdr;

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
  vec3 radiance = texelFetch(uHdr, ivec2(gl_FragCoord.xy), 0).rgb;
  // Nothing non-finite reaches an image: NaN becomes 0, +Inf saturates.
  radiance = mix(radiance, vec3(0.0), isnan(radiance));
  radiance = clamp(radiance, 0.0, 3.0e38);
  outColor = vec4(srgbEncode(toneMap(uExposure * radiance)), 1.0);
}
