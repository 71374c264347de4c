// How normals and the material word are packed into the G-buffer; the encoding is chosen by the
// layout's NORMAL_* define (engine/frame/GBufferLayout.cpp).
#include "shared/light_data.h"

vec2 signNotZero(vec2 v) { return vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0); }

// oct16: the octahedral coordinates in [-1, 1] as whole steps of 1/32767 (codes 0 to 65534 of the
// unorm16 channel), so that 0 and +-1 are exact: an axis normal, a plane's, stays exactly that.
vec4 encodeNormal(vec3 n) {
#if defined(NORMAL_oct16)
  n /= abs(n.x) + abs(n.y) + abs(n.z);
  vec2 p = n.z >= 0.0 ? n.xy : (1.0 - abs(n.yx)) * signNotZero(n.xy);
  return vec4(round((p + 1.0) * 32767.0) / 65535.0, 0.0, 0.0);
#elif defined(NORMAL_rgba8)
  return vec4(n * 0.5 + 0.5, 0.0);
#else
  return vec4(n, 0.0);
#endif
}

vec3 decodeNormal(vec4 e) {
#if defined(NORMAL_oct16)
  vec2 f = (round(e.xy * 65535.0) - 32767.0) / 32767.0;
  vec3 n = vec3(f, 1.0 - abs(f.x) - abs(f.y));
  float t = clamp(-n.z, 0.0, 1.0);
  n.xy -= signNotZero(n.xy) * t;
  return n;
#elif defined(NORMAL_rgba8)
  return e.xyz * 2.0 - 1.0;
#else
  return e.xyz;
#endif
}

// Shading model (0..3) and toon bands (1..256) share one channel: exact in a half float (up to 2048)
// and, divided by 65535, in 16-bit unorm.
#ifdef UNIT_MATERIALS
const float kWordScale = 65535.0;
#else
const float kWordScale = 1.0;
#endif
float encodeModel(int model, float bands) { return (float(model) + 4.0 * bands) / kWordScale; }
int decodeModel(float stored) { return int(stored * kWordScale + 0.5) % 4; }
float decodeBands(float stored) { return floor((stored * kWordScale + 0.5) / 4.0); }

// Colours in [0, 1] (UNIT_MATERIALS, FrameNeeds::unitMaterials) are stored as square roots in 16-bit
// unorm: a step of 2e-5 of the root, finer than a half float's 2^-11 relative above 0.004. Else as they
// are, in half floats.
vec3 encodeColor(vec3 c) {
#ifdef UNIT_MATERIALS
  return sqrt(clamp(c, 0.0, 1.0));
#else
  return c;
#endif
}
vec3 decodeColor(vec3 e) {
#ifdef UNIT_MATERIALS
  return e * e;
#else
  return e;
#endif
}
// The specular channel's fourth value: the Phong family's exponent s in [1, 10000] as log2(s) / 14,
// pbr's alpha in [0, 1] as its square root (unorm); or as it is (half float).
float encodeExponent(float s, int model) {
#ifdef UNIT_MATERIALS
  return model == MODEL_PBR ? sqrt(clamp(s, 0.0, 1.0)) : log2(clamp(s, 1.0, 16384.0)) / 14.0;
#else
  return s;
#endif
}
float decodeExponent(float e, int model) {
#ifdef UNIT_MATERIALS
  return model == MODEL_PBR ? e * e : exp2(e * 14.0);
#else
  return e;
#endif
}
