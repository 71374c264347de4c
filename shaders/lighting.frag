// One light's contribution at the G-buffer pixel under this fragment, added to the HDR target.
#include "common/frame.glsl"
#include "common/gbuffer.glsl"
#include "common/light_terms.glsl"

flat in int vLight;

layout(location = 0) out vec4 outRadiance;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
#ifdef POSITION_FROM_DEPTH
  if (!hasGeometry(pixel)) discard;  // no depth test when the depth buffer is being read
#endif
  Surface s = readGBuffer(pixel);
  Incident light = incident(lights[vLight], s.p);
#ifdef LIGHT_COUNT
  outRadiance = vec4(1.0, reaches(light) ? 1.0 : 0.0, 0.0, 0.0);  // the pair shaded; lit or not
#else
  outRadiance = vec4(weighted(lightTerms(s, light)), 0.0);
#endif
}
