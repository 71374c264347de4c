// A mesh material turned into a Surface per fragment (material_base.glsl has what an alpha test
// alone needs).
#include "common/lighting.glsl"

#include "common/material_base.glsl"

#ifdef HAS_NORMAL_MAPS
uniform mat4 uModelView;
uniform mat3 uNormalMatrix;

// docs/lighting.md, "Normal maps": the texel's tangent-space normal in the frame of the local
// normal and tangent, the tangent made orthogonal to the normal before both go to view space.
vec3 mappedNormal(MeshFragment f) {
  vec3 c = texture(uNormalTexture, slotUv(f, SLOT_NORMAL)).rgb;
  vec3 m = safeNormalize(vec3((2.0 * c.xy - 1.0) * material.shading.z, 2.0 * c.z - 1.0));
  vec3 n0 = safeNormalize(f.localNormal);
  vec3 t = safeNormalize(f.localTangent.xyz - dot(n0, f.localTangent.xyz) * n0);
  vec3 b = cross(n0, t) * (f.localTangent.w < 0.0 ? -1.0 : 1.0);
  mat3 toView = mat3(uModelView);
  return safeNormalize(m.x * safeNormalize(toView * t) + m.y * safeNormalize(toView * b) +
                       m.z * safeNormalize(uNormalMatrix * n0));
}
#endif

// Returns false where MASK alpha discards the fragment.
bool materialSurface(MeshFragment f, out Surface s) {
  vec4 base = baseColor(f);
  if (!kept(base)) return false;
  s.p = f.p;
  s.n = safeNormalize(f.normal);
#ifdef HAS_NORMAL_MAPS
  if (sampled(TEXTURE_NORMAL)) s.n = mappedNormal(f);
#endif
  if (doubleSided() && !gl_FrontFacing) s.n = -s.n;
  s.kd = base.rgb;
  // Defaults are derived from the final rho_d, after texturing (docs/lighting.md).
  s.ka = material.ka.w != 0.0 ? material.ka.rgb : s.kd;
  // Occlusion darkens the ambient term only.
  if (sampled(TEXTURE_OCCLUSION))
    s.ka *= 1.0 + material.shading.w *
                      (texture(uOcclusionTexture, slotUv(f, SLOT_OCCLUSION)).r - 1.0);
  // metallicRoughnessTexture: blue scales metallic, green roughness, for every model
  float metallic = material.emissiveMetallic.w, roughness = material.alphaRoughness.y;
  s.shininess = material.shading.x;
#ifdef HAS_METALLIC_ROUGHNESS
  if (sampled(TEXTURE_METALLIC_ROUGHNESS)) {
    vec4 mr = texture(uMetallicRoughnessTexture, slotUv(f, SLOT_METALLIC_ROUGHNESS));
    metallic *= mr.b;
    roughness *= mr.g;
    if (material.alphaRoughness.z == 0.0) s.shininess = shininessFromRoughness(roughness);
  }
#endif
  s.ks = material.ks.w != 0.0 ? material.ks.rgb : mix(vec3(0.04), s.kd, metallic);
  s.emissive = material.emissiveMetallic.rgb;
  if (sampled(TEXTURE_EMISSIVE))
    s.emissive *= texture(uEmissiveTexture, slotUv(f, SLOT_EMISSIVE)).rgb;
  s.model = shadingModel();
  s.toonBands = material.shading.y;
#ifdef HAS_PBR
  if (s.model == MODEL_PBR) {  // rho_a stays rho; F0 as the Phong family's default rho_s
    s.ks = mix(vec3(0.04), base.rgb, metallic);
    s.kd = base.rgb * (1.0 - metallic);
    s.shininess = pbrAlpha(roughness);
  }
#endif
  return true;
}
