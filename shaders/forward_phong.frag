// Per-pixel forward shading, all lights in one loop: the reference path for the deferred image.
#include "common/frame.glsl"
#include "common/material.glsl"
#include "common/light_terms.glsl"
#include "common/mesh_fragment.glsl"


uniform int uLightCount;

layout(location = 0) out vec4 outRadiance;

void main() {
  Surface s;
  if (!materialSurface(meshFragment(), s)) discard;
  vec3 radiance = unlitRadiance(s);
  for (int i = 0; i < uLightCount; ++i) radiance += weighted(lightTerms(s, incident(lights[i], s.p)));
  outRadiance = vec4(radiance, 1.0);
}
