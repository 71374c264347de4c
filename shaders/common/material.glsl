// A mesh material turned into a Surface per fragment.
#include "common/lighting.glsl"

#include "common/material_params.glsl"

// What a fragment of a mesh brings to its material, interpolated.
struct MeshFragment {
  vec3 p;        // view space
  vec3 normal;   // view space, not normalised
  vec2 uv;
#ifdef HAS_TEXCOORD_1
  vec2 uv1;
#endif
  vec4 color;    // COLOR_0, 1 where the primitive has none
#ifdef HAS_NORMAL_MAPS
  vec3 localNormal;   // the node's local space, where the tangent frame is built
  vec4 localTangent;  // xyz, w the bitangent sign
#endif
};

bool sampled(int bit) { return (uTextures & bit) != 0; }

// The UVs a slot samples at: its set, then its transform.
vec2 slotUv(MeshFragment f, int slot) {
  vec2 uv = f.uv;
#ifdef HAS_TEXCOORD_1
  if ((uUvSets & (1 << slot)) != 0) uv = f.uv1;
#endif
#ifdef HAS_TEXTURE_TRANSFORMS
  uv = (uUvTransforms[slot] * vec3(uv, 1.0)).xy;
#endif
  return uv;
}

#ifdef HAS_NORMAL_MAPS
uniform mat4 uModelView;
uniform mat3 uNormalMatrix;

// docs/lighting.md, "Normal maps": the texel's tangent-space normal in the frame of the local
// normal and tangent, the tangent made orthogonal to the normal before both go to view space.
vec3 mappedNormal(MeshFragment f) {
  vec3 c = texture(uNormalTexture, slotUv(f, SLOT_NORMAL)).rgb;
  vec3 m = safeNormalize(vec3((2.0 * c.xy - 1.0) * uNormalScale, 2.0 * c.z - 1.0));
  vec3 n0 = safeNormalize(f.localNormal);
  vec3 t = safeNormalize(f.localTangent.xyz - dot(n0, f.localTangent.xyz) * n0);
  vec3 b = cross(n0, t) * (f.localTangent.w < 0.0 ? -1.0 : 1.0);
  mat3 toView = mat3(uModelView);
  return safeNormalize(m.x * safeNormalize(toView * t) + m.y * safeNormalize(toView * b) +
                       m.z * safeNormalize(uNormalMatrix * n0));
}
#endif

// rho_d and alpha: baseColorFactor (rgb: kd where given) x texture x COLOR_0.
vec4 baseColor(MeshFragment f) {
  vec4 base = uBaseColor * f.color;
  if (sampled(TEXTURE_BASE_COLOR)) base *= texture(uBaseColorTexture, slotUv(f, SLOT_BASE_COLOR));
  return base;
}

// Returns false where MASK alpha discards the fragment.
bool materialSurface(MeshFragment f, out Surface s) {
  vec4 base = baseColor(f);
  if (uAlphaCutoff >= 0.0 && base.a < uAlphaCutoff) return false;
  s.p = f.p;
  s.n = safeNormalize(f.normal);
#ifdef HAS_NORMAL_MAPS
  if (sampled(TEXTURE_NORMAL)) s.n = mappedNormal(f);
#endif
  if (uDoubleSided != 0 && !gl_FrontFacing) s.n = -s.n;
  s.kd = base.rgb;
  // Defaults are derived from the final rho_d, after texturing (docs/lighting.md).
  s.ka = (uGiven & 1) != 0 ? uKa : s.kd;
  // Occlusion darkens the ambient term only.
  if (sampled(TEXTURE_OCCLUSION))
    s.ka *= 1.0 + uOcclusionStrength *
                      (texture(uOcclusionTexture, slotUv(f, SLOT_OCCLUSION)).r - 1.0);
  s.ks = (uGiven & 2) != 0 ? uKs : mix(vec3(0.04), s.kd, uMetallic);
  s.emissive = uEmissive;
  if (sampled(TEXTURE_EMISSIVE))
    s.emissive *= texture(uEmissiveTexture, slotUv(f, SLOT_EMISSIVE)).rgb;
  s.shininess = uShininess;
  s.model = shadingModel();
  s.toonBands = uToonBands;
  return true;
}
