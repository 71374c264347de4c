// Reading the G-buffer back into a Surface. The channel locations (GBUFFER_*) come from the channel
// table in engine/render/GBufferLayout.cpp; the packing below is the one gbuffer.frag writes.
#include "common/lighting.glsl"

layout(binding = GBUFFER_ALBEDO) uniform sampler2D gAlbedo;      // kd.rgb, model
layout(binding = GBUFFER_NORMAL) uniform sampler2D gNormal;      // n.xyz, toon bands
layout(binding = GBUFFER_SPECULAR) uniform sampler2D gSpecular;  // ks.rgb, shininess
layout(binding = GBUFFER_AMBIENT) uniform sampler2D gAmbient;    // ka.rgb
layout(binding = GBUFFER_EMISSIVE) uniform sampler2D gEmissive;  // emissive.rgb
layout(binding = GBUFFER_POSITION) uniform sampler2D gPosition;  // view-space p.xyz

Surface readGBuffer(ivec2 pixel) {
  vec4 albedo = texelFetch(gAlbedo, pixel, 0);
  vec4 normal = texelFetch(gNormal, pixel, 0);
  vec4 specular = texelFetch(gSpecular, pixel, 0);
  Surface s;
  s.p = texelFetch(gPosition, pixel, 0).xyz;
  s.n = safeNormalize(normal.xyz);  // re-normalised: the channel rounds to half precision
  s.kd = albedo.rgb;
  s.ks = specular.rgb;
  s.ka = texelFetch(gAmbient, pixel, 0).rgb;
  s.emissive = texelFetch(gEmissive, pixel, 0).rgb;
  s.shininess = specular.a;
  s.model = int(albedo.a + 0.5);
  s.toonBands = normal.w;
  return s;
}
