// deferred-fullscreen: one fullscreen pass that loops over every light at every pixel (the common
// tutorial's deferred shading; what the light volumes and tiles improve on).
#include "common/frame.glsl"
#include "common/gbuffer.glsl"
#include "common/light_terms.glsl"

uniform int uLightCount;

layout(location = 0) out vec4 outRadiance;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
#ifdef POSITION_FROM_DEPTH
  if (!hasGeometry(pixel)) discard;  // no depth test when the depth buffer is being read
#endif
  Surface s = readGBuffer(pixel);
  vec3 radiance = unlitRadiance(s);
  float lit = 0.0;
  for (int i = 0; i < uLightCount; ++i) {
    Incident light = incident(lights[i], s.p);
    if (reaches(light)) lit += 1.0;
    radiance += weighted(lightTerms(s, light));
  }
#ifdef LIGHT_COUNT
  radiance = vec3(float(uLightCount), lit, 0.0);  // pairs shaded, pairs the light reaches
#endif
  outRadiance = vec4(radiance, 1.0);
}
