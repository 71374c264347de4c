// A casting light's visibility V from its shadow maps (ShadowPass): docs/lighting.md, "Shadows".
// Every map of the light is a layer of one depth array. A directional light's cascade is the first
// whose depth reaches the point's, a spot has one map, a cube's face is the first of its six that
// holds the point; a point a map does not hold (with room for the filter kernel) tries the next.
#include "shared/bindings.h"
#include "shared/light_data.h"

layout(std140, binding = BINDING_SHADOW_MAPS) uniform ShadowMaps {
  GpuShadowMap shadowMaps[SHADOW_LAYERS_MAX];
};
layout(binding = UNIT_SHADOW_MAPS) uniform sampler2DArrayShadow uShadowMaps;

// V at s of the light whose maps start at `first`, and the layer that gave it (-1: none holds s,
// where nothing casts). All of the work is inside the loop over the layers: llvmpipe runs both
// sides of a branch on every lane, but skips a loop that no lane enters (a light that does not
// reach the pixel).
float visibility(Surface s, int first, out int layer) {
  int last = first + int(shadowMaps[first].info.w) - 1;
  layer = first;
  while (layer < last && -s.p.z > shadowMaps[layer].reach.x) ++layer;
  float size = float(textureSize(uShadowMaps, 0).x);
  for (; layer <= last; ++layer) {
    vec4 q = shadowMaps[layer].viewToMap * vec4(s.p, 1.0);
    vec4 info = shadowMaps[layer].info;
    float inside = q.w * (1.0 - 2.0 * (info.y + 1.0) / size);
    if (q.w <= 0.0 || abs(q.x) > inside || abs(q.y) > inside) continue;
    // Normal offset: the lookup moves off the surface by a number of this map's texels there.
    vec4 o = q + shadowMaps[layer].viewToMap * vec4(s.n * (info.z * info.x * q.w), 0.0);
    vec3 c = o.xyz / o.w * 0.5 + 0.5;
    if (c.z >= 1.0) return 1.0;  // past the map's far plane: past what the map holds
    int radius = int(info.y);
    float lit = 0.0;
    for (int y = -radius; y <= radius; ++y)
      for (int x = -radius; x <= radius; ++x)
        lit += textureGrad(uShadowMaps, vec4(c.xy + vec2(x, y) / size, float(layer), c.z), vec2(0.0), vec2(0.0));
    float taps = float(2 * radius + 1);
    return lit / (taps * taps);
  }
  layer = -1;
  return 1.0;
}

float visibility(Surface s, int first) {
  int layer;
  return visibility(s, first, layer);
}
