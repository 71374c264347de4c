// Emissive and ambient, counted once per pixel (not per light): the first write of the HDR target.
#include "common/frame.glsl"
#include "common/gbuffer.glsl"

layout(location = 0) out vec4 outRadiance;

void main() {
  Surface s = readGBuffer(ivec2(gl_FragCoord.xy));
  outRadiance = vec4(frame.terms.x * s.emissive + frame.terms.y * s.ka * frame.ambient.rgb, 1.0);
}
