// A mesh material turned into a Surface per fragment.
#include "common/lighting.glsl"

#include "common/material_params.glsl"

// Returns false where MASK alpha discards the fragment.
bool materialSurface(vec3 p, vec3 normal, vec2 uv, out Surface s) {
  vec4 base = uBaseColor;
  if ((uTextures & 1) != 0) base *= texture(uBaseColorTexture, uv);
  if (uAlphaCutoff >= 0.0 && base.a < uAlphaCutoff) return false;
  s.p = p;
  s.n = safeNormalize(normal);
  if (uDoubleSided != 0 && !gl_FrontFacing) s.n = -s.n;
  s.kd = base.rgb;
  // Defaults are derived from the final rho_d, after texturing (docs/lighting.md).
  s.ka = (uGiven & 1) != 0 ? uKa : s.kd;
  s.ks = (uGiven & 2) != 0 ? uKs : mix(vec3(0.04), s.kd, uMetallic);
  s.emissive = uEmissive;
  if ((uTextures & 2) != 0) s.emissive *= texture(uEmissiveTexture, uv).rgb;
  s.shininess = uShininess;
  s.model = shadingModel();
  s.toonBands = uToonBands;
  return true;
}
