// Per-pixel forward shading, all lights in one loop: the reference path for the deferred image.
#include "common/frame.glsl"
#include "common/material.glsl"
#include "common/mesh_fragment.glsl"


uniform int uLightCount;

layout(location = 0) out vec4 outRadiance;

void main() {
  Surface s;
  if (!materialSurface(meshFragment(), s)) discard;
  vec3 radiance = frame.terms.x * s.emissive + frame.terms.y * s.ka * frame.ambient.rgb;
  for (int i = 0; i < uLightCount; ++i) {
    Terms t = shade(s, incident(lights[i], s.p), frame.options.y != 0);
    radiance += frame.terms.z * t.diffuse + frame.terms.w * t.specular;
  }
  outRadiance = vec4(radiance, 1.0);
}
