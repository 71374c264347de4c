// What a mesh fragment brings to its material, and its base colour: all that an alpha test needs
// (the depth-only depth.frag), and what material.glsl builds a Surface from.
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

bool sampled(int bit) { return (uDraw.x & bit) != 0; }

// The UVs a slot samples at: its set, then its transform.
vec2 slotUv(MeshFragment f, int slot) {
  vec2 uv = f.uv;
#ifdef HAS_TEXCOORD_1
  if ((uDraw.z & (1 << slot)) != 0) uv = f.uv1;
#endif
#ifdef HAS_TEXTURE_TRANSFORMS
  uv = (mat3(material.uvTransforms[slot]) * vec3(uv, 1.0)).xy;
#endif
  return uv;
}

// rho_d and alpha: baseColorFactor (rgb: kd where given) x texture x COLOR_0.
vec4 baseColor(MeshFragment f) {
  vec4 base = material.baseColor * f.color;
  if (sampled(TEXTURE_BASE_COLOR)) base *= texture(uBaseColorTexture, slotUv(f, SLOT_BASE_COLOR));
  return base;
}

// MASK's alpha test: false where the fragment is discarded (OPAQUE and BLEND keep every one).
bool kept(vec4 base) {
  return material.alphaRoughness.x < 0.0 || base.a >= material.alphaRoughness.x;
}
