// G-buffer channels and the light-count heat map, as displayable 8-bit colours.
#include "common/frame.glsl"
#include "common/gbuffer.glsl"

layout(binding = UNIT_HDR) uniform sampler2D uLightCount;

uniform int uView;
uniform vec2 uDepthRange;   // nearest and farthest view distance of the scene, for the depth ramp
uniform float uExtent;      // scene radius, for the position view
uniform float uMaxCount;    // light count that maps to the top of the heat ramp
uniform vec2 uTileOrigin;   // a thumbnail's corner in the target (0 for the full view)
uniform float uTileScale;   // G-buffer pixels per target pixel (1 for the full view)

layout(location = 0) out vec4 outColor;

vec3 heat(float t) {
  // black -> blue -> cyan -> green -> yellow -> red -> white
  const vec3 ramp[7] = vec3[](vec3(0), vec3(0, 0, 1), vec3(0, 1, 1), vec3(0, 1, 0), vec3(1, 1, 0), vec3(1, 0, 0), vec3(1));
  float x = clamp(t, 0.0, 1.0) * 6.0;
  int i = min(int(x), 5);
  return mix(ramp[i], ramp[i + 1], x - float(i));
}

void main() {
  ivec2 pixel = ivec2((gl_FragCoord.xy - uTileOrigin) * uTileScale);
  bool geometry = hasGeometry(pixel);
  vec3 c = vec3(0.0);
  if (uView == DEBUG_VIEW_LIGHT_COUNT) {
    float n = texelFetch(uLightCount, pixel, 0).r;
    c = n > 0.0 ? heat(log2(1.0 + n) / log2(1.0 + uMaxCount)) : vec3(0.0);
  } else if (geometry) {
    Surface s = readGBuffer(pixel);
    if (uView == DEBUG_VIEW_ALBEDO) c = pow(clamp(s.kd, 0.0, 1.0), vec3(1.0 / 2.2));
    else if (uView == DEBUG_VIEW_NORMAL) c = s.n * 0.5 + 0.5;
    else if (uView == DEBUG_VIEW_DEPTH) c = vec3(1.0 - clamp((-s.p.z - uDepthRange.x) / (uDepthRange.y - uDepthRange.x), 0.0, 1.0));
    else if (uView == DEBUG_VIEW_POSITION) c = clamp(s.p / uExtent * 0.5 + 0.5, 0.0, 1.0);
    else c = vec3(log(s.shininess) / log(10000.0), float(s.model) / 2.0, s.toonBands / 8.0);
  }
  outColor = vec4(c, 1.0);
}
