// A casting light's visibility V from its shadow maps (ShadowPass): docs/lighting.md, "Shadows".
// Every map of the light is a layer of one depth array. A directional light's cascade is the first
// whose depth reaches the point's, a spot has one map, a cube's face is the first of its six that
// holds the point; a point a map does not hold (with room for the filter kernel) tries the next.
#include "shared/bindings.h"
#include "shared/light_data.h"

layout(std430, binding = BINDING_SHADOW_MAPS) readonly buffer ShadowMaps { GpuShadowMap shadowMaps[]; };
layout(binding = UNIT_SHADOW_MAPS) uniform sampler2DArrayShadow uShadowMaps;

// The layer of the light's maps that holds s (room left for the kernel), and s in its clip space
// (q); -1 where none does.
int shadowLayer(Surface s, int first, out vec4 q) {
  int last = first + int(shadowMaps[first].info.w) - 1;
  int layer = first;
  while (layer < last && -s.p.z > shadowMaps[layer].reach.x) ++layer;
  float size = float(textureSize(uShadowMaps, 0).x);
  for (; layer <= last; ++layer) {
    q = shadowMaps[layer].viewToMap * vec4(s.p, 1.0);
    float inside = q.w * (1.0 - 2.0 * (shadowMaps[layer].info.y + 1.0) / size);
    if (q.w > 0.0 && abs(q.x) <= inside && abs(q.y) <= inside) return layer;
  }
  return -1;
}

float visibility(Surface s, int first) {
  vec4 q;
  int layer = shadowLayer(s, first, q);
  if (layer < 0) return 1.0;  // in no map: nothing casts there
  GpuShadowMap map = shadowMaps[layer];
  int radius = int(map.info.y);
  float size = float(textureSize(uShadowMaps, 0).x);
  // Normal offset: the lookup moves off the surface by a number of this map's texels there.
  vec4 o = q + map.viewToMap * vec4(s.n * (map.info.z * map.info.x * q.w), 0.0);
  vec3 c = o.xyz / o.w * 0.5 + 0.5;
  if (c.z >= 1.0) return 1.0;  // past the map's far plane: past what the map holds
  float lit = 0.0;
  for (int y = -radius; y <= radius; ++y)
    for (int x = -radius; x <= radius; ++x)
      lit += textureGrad(uShadowMaps, vec4(c.xy + vec2(x, y) / size, float(layer), c.z), vec2(0.0), vec2(0.0));
  float taps = float(2 * radius + 1);
  return lit / (taps * taps);
}
