// Emissive and ambient, counted once per pixel (not per light): the first write of the HDR target.
#include "common/frame.glsl"
#include "common/gbuffer.glsl"
#include "common/light_terms.glsl"

layout(location = 0) out vec4 outRadiance;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
#ifdef POSITION_FROM_DEPTH
  if (!hasGeometry(pixel)) discard;  // no depth test when the depth buffer is being read
#endif
  Surface s = readGBuffer(pixel);
  outRadiance = vec4(unlitRadiance(s), 1.0);
}
