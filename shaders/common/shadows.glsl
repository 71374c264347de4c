// A casting light's visibility V from its shadow maps (ShadowPass): docs/lighting.md, "Shadows".
// Every map of the light is a layer of one depth array; the first layer whose map holds the point
// (with room for the filter kernel) answers: the finest cascade, the spot's map, or a cube face.
#include "shared/bindings.h"
#include "shared/light_data.h"

layout(std430, binding = BINDING_SHADOW_MAPS) readonly buffer ShadowMaps { GpuShadowMap shadowMaps[]; };
layout(binding = UNIT_SHADOW_MAPS) uniform sampler2DArrayShadow uShadowMaps;

float visibility(Surface s, int first) {
  int layers = int(shadowMaps[first].info.w);
  float size = float(textureSize(uShadowMaps, 0).x);
  for (int layer = first; layer < first + layers; ++layer) {
    GpuShadowMap map = shadowMaps[layer];
    int radius = int(map.info.y);
    vec4 q = map.viewToMap * vec4(s.p, 1.0);
    float inside = q.w * (1.0 - 2.0 * (float(radius) + 1.0) / size);
    if (q.w <= 0.0 || abs(q.x) > inside || abs(q.y) > inside) continue;
    // Normal offset: the lookup moves off the surface by a number of this map's texels there.
    vec4 o = map.viewToMap * vec4(s.p + s.n * (map.info.z * map.info.x * q.w), 1.0);
    vec3 c = o.xyz / o.w * 0.5 + 0.5;
    if (c.z >= 1.0) return 1.0;  // past the map's far plane: past what the map holds
    float lit = 0.0;
    for (int y = -radius; y <= radius; ++y)
      for (int x = -radius; x <= radius; ++x)
        lit += textureGrad(uShadowMaps, vec4(c.xy + vec2(x, y) / size, float(layer), c.z), vec2(0.0), vec2(0.0));
    float taps = float(2 * radius + 1);
    return lit / (taps * taps);
  }
  return 1.0;  // in no map: nothing casts there
}
