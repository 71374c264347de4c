#include "common/frame.glsl"
#include "common/material.glsl"

in vec3 vPosition;
in vec3 vNormal;
in vec2 vTexcoord;

layout(location = GBUFFER_ALBEDO) out vec4 outAlbedo;
layout(location = GBUFFER_NORMAL) out vec4 outNormal;
layout(location = GBUFFER_SPECULAR) out vec4 outSpecular;
layout(location = GBUFFER_AMBIENT) out vec4 outAmbient;
layout(location = GBUFFER_EMISSIVE) out vec4 outEmissive;
layout(location = GBUFFER_POSITION) out vec4 outPosition;

void main() {
  Surface s;
  if (!materialSurface(vPosition, vNormal, vTexcoord, s)) discard;
  outAlbedo = vec4(s.kd, float(s.model));
  outNormal = vec4(s.n, s.toonBands);
  outSpecular = vec4(s.ks, s.shininess);
  outAmbient = vec4(s.ka, 1.0);
  outEmissive = vec4(s.emissive, 1.0);
  outPosition = vec4(s.p, 1.0);
}
