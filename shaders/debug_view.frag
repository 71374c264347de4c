// G-buffer channels and the light-count heat map, as displayable 8-bit colours.
#include "common/frame.glsl"
#include "common/gbuffer.glsl"
#ifdef HAS_SHADOWS
#include "common/shadows.glsl"
layout(binding = UNIT_SHADOW_TEXELS) uniform sampler2DArray uShadowTexels;
#endif

layout(binding = UNIT_HDR) uniform sampler2D uLightCount;

uniform int uView;
uniform vec2 uDepthRange;   // nearest and farthest view distance of the scene, for the depth ramp
uniform float uExtent;      // scene radius, for the position view
uniform float uMaxCount;    // light count that maps to the top of the heat ramp
uniform int uLights;        // the shadows view: the lights searched for the first that casts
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

// The first casting light's V over grey, tinted by the map that gives it: cascades (or cube faces)
// red, green, blue, yellow, magenta, cyan; grey where no light casts or no map holds the point.
vec3 shadowView(Surface s) {
#ifdef HAS_SHADOWS
  const vec3 tint[6] = vec3[](vec3(1, 0.3, 0.3), vec3(0.3, 1, 0.3), vec3(0.3, 0.3, 1), vec3(1, 1, 0.3), vec3(1, 0.3, 1), vec3(0.3, 1, 1));
  for (int i = 0; i < uLights; ++i) {
    int first = int(lights[i].radiance.w);
    if (first < 0) continue;
    int layer;
    float v = visibility(s, first, layer);
    if (layer < 0) break;
    return tint[(layer - first) % 6] * (0.2 + 0.8 * v);
  }
#endif
  return vec3(0.5);
}

// Every shadow-map layer as a square, in rows from the top left (a light's layers in turn: cascades
// near to far, cube faces +x -x +y -y +z -z), its depth in grey, linear from white at the near plane
// to black at the far plane (and where nothing was drawn); dark blue where the frame has no maps.
vec3 shadowMapView(ivec2 pixel) {
#ifdef HAS_SHADOWS
  int layers = textureSize(uShadowTexels, 0).z;
  int columns = int(ceil(sqrt(float(layers))));
  int rows = (layers + columns - 1) / columns;
  ivec2 size = textureSize(gDepth, 0);
  int side = min(size.x / columns, size.y / rows);
  ivec2 cell = ivec2(pixel.x, size.y - 1 - pixel.y) / side;  // from the top left
  int layer = cell.y * columns + cell.x;
  if (cell.x >= columns || layer >= layers) return vec3(0.0);
  vec2 uv = (vec2(pixel.x, size.y - 1 - pixel.y) - vec2(cell * side) + 0.5) / float(side);
  float d = texture(uShadowTexels, vec3(uv.x, 1.0 - uv.y, float(layer))).r;
  float k = shadowMaps[layer].reach.y;  // a perspective map's near / far
  if (k > 0.0) d = (2.0 * k / (1.0 + k - (2.0 * d - 1.0) * (1.0 - k)) - k) / (1.0 - k);
  return vec3(1.0 - d);
#else
  return vec3(0.0, 0.0, 0.3);
#endif
}

void main() {
  ivec2 pixel = ivec2((gl_FragCoord.xy - uTileOrigin) * uTileScale);
  bool geometry = hasGeometry(pixel);
  vec3 c = vec3(0.0);
  if (uView == DEBUG_VIEW_SHADOW_MAPS) {
    c = shadowMapView(pixel);
  } else if (uView == DEBUG_VIEW_LIGHT_COUNT) {
    float n = texelFetch(uLightCount, pixel, 0).r;
    c = n > 0.0 ? heat(log2(1.0 + n) / log2(1.0 + uMaxCount)) : vec3(0.0);
  } else if (geometry) {
    Surface s = readGBuffer(pixel);
    if (uView == DEBUG_VIEW_ALBEDO) c = pow(clamp(s.kd, 0.0, 1.0), vec3(1.0 / 2.2));
    else if (uView == DEBUG_VIEW_NORMAL) c = s.n * 0.5 + 0.5;
    else if (uView == DEBUG_VIEW_DEPTH) c = vec3(1.0 - clamp((-s.p.z - uDepthRange.x) / (uDepthRange.y - uDepthRange.x), 0.0, 1.0));
    else if (uView == DEBUG_VIEW_POSITION) c = clamp(s.p / uExtent * 0.5 + 0.5, 0.0, 1.0);
    else if (uView == DEBUG_VIEW_SHADOWS) c = shadowView(s);
    else  // pbr's shininess is alpha = roughness^2
      c = vec3(s.model == MODEL_PBR ? sqrt(s.shininess) : log(s.shininess) / log(10000.0),
               float(s.model) / 3.0, s.toonBands / 8.0);
  }
  outColor = vec4(c, 1.0);
}
