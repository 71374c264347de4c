// A blended surface (alphaMode BLEND) over the lit opaque image: the full local model (emission,
// ambient, every light) premultiplied by its alpha, for the blend L = a Ls + (1 - a) L_behind.
// With LIGHT_BINS the point and spot lights come from the fragment's bin of the frame's
// LightBinPass (its screen tile, and its depth slice where the bins have several).
#include "common/frame.glsl"
#include "common/material.glsl"
#include "common/light_terms.glsl"
#include "common/mesh_fragment.glsl"
#ifdef LIGHT_BINS
#include "common/light_bins.glsl"
#endif

uniform int uDirectionalCount;  // lights[0, uDirectionalCount) reach every pixel (LightList)
uniform int uLightCount;

layout(location = 0) out vec4 outRadiance;

vec3 lightRadiance(Surface s, int i) {
  return weighted(lightTerms(s, incident(lights[i], s.p)));
}

void main() {
  MeshFragment f = meshFragment();
  Surface s;
  materialSurface(f, s);  // BLEND has no alpha cutoff
  float alpha = clamp(baseColor(f).a, 0.0, 1.0);
  vec3 radiance = unlitRadiance(s);
#ifdef LIGHT_BINS
  for (int i = 0; i < uDirectionalCount; ++i) radiance += lightRadiance(s, i);
  BinList list = binList(uvec2(gl_FragCoord.xy) / uint(BIN_TILE), sliceOf(-s.p.z),
                         uDirectionalCount, uLightCount);
  for (uint k = 0u; k < list.count; ++k)
    radiance += lightRadiance(s, int(binLight(list, k, uDirectionalCount)));
#else
  for (int i = 0; i < uLightCount; ++i) radiance += lightRadiance(s, i);
#endif
  outRadiance = vec4(alpha * radiance, alpha);
}
