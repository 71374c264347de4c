// A mesh material as per-draw uniforms (set by GpuScene), turned into a Surface per fragment.
#include "common/lighting.glsl"

uniform vec4 uBaseColor;       // baseColorFactor, rgb replaced by kd when given
uniform vec3 uEmissive;
uniform float uMetallic;
uniform vec3 uKa;
uniform vec3 uKs;
uniform int uGiven;            // bit 0: ka given, bit 1: ks given
uniform float uShininess;      // clamped to [1, 10000]
uniform int uModel;
uniform float uToonBands;
uniform int uTextures;         // bit 0: base colour, bit 1: emissive (only with texcoords)
uniform float uAlphaCutoff;    // < 0: no alpha test
uniform int uDoubleSided;

layout(binding = 0) uniform sampler2D uBaseColorTexture;
layout(binding = 1) uniform sampler2D uEmissiveTexture;

// Returns false where MASK alpha discards the fragment.
bool materialSurface(vec3 p, vec3 normal, vec2 uv, out Surface s) {
  vec4 base = uBaseColor;
  if ((uTextures & 1) != 0) base *= texture(uBaseColorTexture, uv);
  if (uAlphaCutoff >= 0.0 && base.a < uAlphaCutoff) return false;
  s.p = p;
  s.n = safeNormalize(normal);
  if (uDoubleSided != 0 && !gl_FrontFacing) s.n = -s.n;
  s.kd = base.rgb;
  // Defaults are derived from the final rho_d, after texturing (LIGHTING.md).
  s.ka = (uGiven & 1) != 0 ? uKa : s.kd;
  s.ks = (uGiven & 2) != 0 ? uKs : mix(vec3(0.04), s.kd, uMetallic);
  s.emissive = uEmissive;
  if ((uTextures & 2) != 0) s.emissive *= texture(uEmissiveTexture, uv).rgb;
  s.shininess = uShininess;
  s.model = frame.options.x >= 0 ? frame.options.x : uModel;
  s.toonBands = uToonBands;
  return true;
}
