// Reading the G-buffer back into a Surface. The channel locations (GBUFFER_*) and encodings come from the
// layout (engine/frame/GBufferLayout.cpp); a channel the scene does not need is absent, and its value
// is what every material has (no specular, rho_a = rho_d, no emission).
#include "common/gbuffer_encoding.glsl"
#include "shared/bindings.h"
#include "common/lighting.glsl"

layout(binding = UNIT_GBUFFER + GBUFFER_ALBEDO) uniform sampler2D gAlbedo;  // kd.rgb, model + 4 x toon bands
layout(binding = UNIT_GBUFFER + GBUFFER_NORMAL) uniform sampler2D gNormal;
#ifdef GBUFFER_SPECULAR
layout(binding = UNIT_GBUFFER + GBUFFER_SPECULAR) uniform sampler2D gSpecular;  // ks.rgb, shininess
#endif
#ifdef GBUFFER_AMBIENT
layout(binding = UNIT_GBUFFER + GBUFFER_AMBIENT) uniform sampler2D gAmbient;  // ka.rgb
#endif
#ifdef GBUFFER_EMISSIVE
layout(binding = UNIT_GBUFFER + GBUFFER_EMISSIVE) uniform sampler2D gEmissive;  // emissive.rgb
#endif
#ifdef GBUFFER_POSITION
layout(binding = UNIT_GBUFFER + GBUFFER_POSITION) uniform sampler2D gPosition;  // view-space p.xyz
#endif
layout(binding = UNIT_DEPTH) uniform sampler2D gDepth;

bool hasGeometry(ivec2 pixel) { return texelFetch(gDepth, pixel, 0).r < 1.0; }

vec3 readPosition(ivec2 pixel) {
#ifdef GBUFFER_POSITION
  return texelFetch(gPosition, pixel, 0).xyz;
#else
  // Rebuilt from depth at the pixel centre through the inverse projection.
  vec2 ndc = (vec2(pixel) + 0.5) / vec2(textureSize(gDepth, 0)) * 2.0 - 1.0;
  vec4 p = frame.inverseProjection * vec4(ndc, texelFetch(gDepth, pixel, 0).r * 2.0 - 1.0, 1.0);
  return p.xyz / p.w;
#endif
}

Surface readGBuffer(ivec2 pixel) {
  vec4 albedo = texelFetch(gAlbedo, pixel, 0);
  Surface s;
  s.p = readPosition(pixel);
  s.n = safeNormalize(decodeNormal(texelFetch(gNormal, pixel, 0)));  // re-normalised after rounding
  s.kd = decodeColor(albedo.rgb);
  s.model = decodeModel(albedo.a);
  s.toonBands = decodeBands(albedo.a);
#ifdef GBUFFER_SPECULAR
  vec4 specular = texelFetch(gSpecular, pixel, 0);
  s.ks = decodeColor(specular.rgb);
  s.shininess = decodeExponent(specular.a, s.model);
#else
  s.ks = vec3(0.0);
  s.shininess = 1.0;
#endif
#ifdef GBUFFER_AMBIENT
  s.ka = decodeColor(texelFetch(gAmbient, pixel, 0).rgb);
#else
  s.ka = s.kd;
#endif
#ifdef GBUFFER_EMISSIVE
  s.emissive = texelFetch(gEmissive, pixel, 0).rgb;
#else
  s.emissive = vec3(0.0);
#endif
  return s;
}
