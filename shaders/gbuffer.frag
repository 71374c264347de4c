#include "common/frame.glsl"
#include "common/gbuffer_encoding.glsl"
#include "common/material.glsl"
#include "common/mesh_fragment.glsl"


// Only the channels the layout holds are written (engine/frame/GBufferLayout.cpp).
layout(location = GBUFFER_ALBEDO) out vec4 outAlbedo;
layout(location = GBUFFER_NORMAL) out vec4 outNormal;
#ifdef GBUFFER_SPECULAR
layout(location = GBUFFER_SPECULAR) out vec4 outSpecular;
#endif
#ifdef GBUFFER_AMBIENT
layout(location = GBUFFER_AMBIENT) out vec4 outAmbient;
#endif
#ifdef GBUFFER_EMISSIVE
layout(location = GBUFFER_EMISSIVE) out vec4 outEmissive;
#endif
#ifdef GBUFFER_POSITION
layout(location = GBUFFER_POSITION) out vec4 outPosition;
#endif

void main() {
  Surface s;
  if (!materialSurface(meshFragment(), s)) discard;
  outAlbedo = vec4(encodeColor(s.kd), encodeModel(s.model, s.toonBands));
  outNormal = encodeNormal(s.n);
#ifdef GBUFFER_SPECULAR
  outSpecular = vec4(encodeColor(s.ks), encodeExponent(s.shininess, s.model));
#endif
#ifdef GBUFFER_AMBIENT
  outAmbient = vec4(encodeColor(s.ka), 1.0);
#endif
#ifdef GBUFFER_EMISSIVE
  outEmissive = vec4(s.emissive, 1.0);
#endif
#ifdef GBUFFER_POSITION
  outPosition = vec4(s.p, 1.0);
#endif
}
