// How normals and the material word are packed into the G-buffer; the encoding is chosen by the
// layout's NORMAL_* define (engine/frame/GBufferLayout.cpp).

vec2 signNotZero(vec2 v) { return vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0); }

vec4 encodeNormal(vec3 n) {
#if defined(NORMAL_oct16)
  n /= abs(n.x) + abs(n.y) + abs(n.z);
  vec2 p = n.z >= 0.0 ? n.xy : (1.0 - abs(n.yx)) * signNotZero(n.xy);
  return vec4(p * 0.5 + 0.5, 0.0, 0.0);
#elif defined(NORMAL_rgba8)
  return vec4(n * 0.5 + 0.5, 0.0);
#else
  return vec4(n, 0.0);
#endif
}

vec3 decodeNormal(vec4 e) {
#if defined(NORMAL_oct16)
  vec2 f = e.xy * 2.0 - 1.0;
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

// Shading model (0..2) and toon bands (1..256) share one half-float: exact up to 2048.
float encodeModel(int model, float bands) { return float(model) + 4.0 * bands; }
int decodeModel(float word) { return int(word + 0.5) % 4; }
float decodeBands(float word) { return floor((word + 0.5) / 4.0); }
