// The formulas of docs/lighting.md in GLSL. engine/shading/Shading.hpp is the same code in C++ (double), the reference the
// tests compare against: change both or neither.
#include "shared/light_data.h"

// Shader variants: the renderer defines HAS_<MODEL> and HAS_<LIGHT> for what the scene has; without any,
// everything is compiled in.
#if !defined(HAS_PHONG) && !defined(HAS_BLINN_PHONG) && !defined(HAS_TOON) && !defined(HAS_PBR)
#define HAS_PHONG
#define HAS_BLINN_PHONG
#define HAS_TOON
#define HAS_PBR
#endif
#if !defined(HAS_DIRECTIONAL) && !defined(HAS_POINT) && !defined(HAS_SPOT)
#define HAS_DIRECTIONAL
#define HAS_POINT
#define HAS_SPOT
#endif

// Every normalize is guarded so a zero vector gives zero, not NaN.
vec3 safeNormalize(vec3 x) { return x * inversesqrt(max(dot(x, x), 1e-12)); }

// pow() is only ever called with a base in (0, 1] and an exponent >= 1; 0 gives 0 (GLSL leaves pow(0, y) loose).
float safePow(float base, float exponent) { return base > 0.0 ? pow(min(base, 1.0), exponent) : 0.0; }

// att(d) = clamp(1 - (d/range)^4, 0, 1) / max(d^2, 1e-8), from d^2 alone: no square root.
float attenuation(float d2, float range) {
  float q = d2 * (1.0 / max(range * range, 1e-37));  // (d/range)^2
  return clamp(1.0 - q * q, 0.0, 1.0) / max(d2, 1e-8);
}

float spotFactor(float cd, vec4 spot) {
  float t = clamp(cd * spot.x + spot.y, 0.0, 1.0);
  return t * t * (spot.z > 0.0 ? safePow(cd, spot.z) : 1.0);
}

// pbr's surface in the same fields: kd is c_diff = rho (1 - metallic), ks is F0 and shininess is
// alpha = roughness^2 (material.glsl).
struct Surface {
  vec3 p;   // view space
  vec3 n;   // unit, on the viewer's side for double-sided materials
  vec3 kd, ks, ka, emissive;
  float shininess;  // in [1, 10000]; pbr's alpha
  int model;        // MODEL_*
  float toonBands;
};

// Unit direction toward the light and the light's colour arriving at p: Lk = colour·I·att·spot;
// and the light's first shadow map (-1: it casts none), for its visibility (light_terms.glsl).
struct Incident {
  vec3 l;
  vec3 radiance;
  int shadow;
};

// A point or spot light (the light volumes and tiles hold no directional light).
Incident incidentPunctual(GpuLight light, vec3 p) {
  vec3 toLight = light.positionRange.xyz - p;
  float d2 = dot(toLight, toLight);
  Incident result = Incident(toLight * inversesqrt(max(d2, 1e-12)),
                             light.radiance.rgb * attenuation(d2, light.positionRange.w), int(light.radiance.w));
#ifdef HAS_SPOT
  if (int(light.directionType.w) == LIGHT_SPOT)
    result.radiance *= spotFactor(dot(light.directionType.xyz, -result.l), light.spot);
#endif
  return result;
}

Incident incident(GpuLight light, vec3 p) {
#ifdef HAS_DIRECTIONAL
  if (int(light.directionType.w) == LIGHT_DIRECTIONAL)
    return Incident(safeNormalize(-light.directionType.xyz), light.radiance.rgb, int(light.radiance.w));
#endif
  return incidentPunctual(light, p);
}

// The light-count view's second number: a pair is lit where the light reaches the pixel at all.
bool reaches(Incident light) { return any(greaterThan(light.radiance, vec3(0.0))); }

struct Terms {
  vec3 diffuse;
  vec3 specular;
};

#ifdef HAS_PBR
// glTF's BRDF times n·l (docs/lighting.md, "The glTF model") as three factors of the light's
// colour, linear in the surface's colours: f·(n·l) = c_diff (1 - F0) x + F0 y + (1 - F0) z, with
// x = (1 - (1 - v·h)^5)(n·l)/π the diffuse lobe, y = D·Vis·(n·l) the specular lobe at F = 1 and
// z = (1 - v·h)^5 y its Fresnel rise, since F = F0 + (1 - F0)(1 - v·h)^5. Gouraud sums them per
// vertex; per pixel, shade() forms the terms at once.
vec3 pbrFactors(vec3 n, vec3 l, vec3 v, float ndotl, float alpha) {
  const float PI = 3.14159265358979;
  vec3 h = safeNormalize(l + v);
  float nl = clamp(ndotl, 0.0, 1.0), nv = clamp(dot(n, v), 0.0, 1.0);
  float nh = clamp(dot(n, h), 0.0, 1.0), x = 1.0 - clamp(dot(v, h), 0.0, 1.0);
  float x5 = x * x * x * x * x, a2 = alpha * alpha;
  float d = nh * nh * (a2 - 1.0) + 1.0;
  float sum = nl * sqrt(nv * nv * (1.0 - a2) + a2) + nv * sqrt(nl * nl * (1.0 - a2) + a2);
  float y = sum > 0.0 ? a2 / (PI * d * d) * 0.5 / sum * nl : 0.0;
  return vec3((1.0 - x5) * nl / PI, y, x5 * y);
}
#endif

Terms shade(Surface s, Incident light, bool toonSpecular) {
  vec3 e = safeNormalize(-s.p);
  float ndotl = dot(s.n, light.l);
  if (ndotl <= 0.0) return Terms(vec3(0.0), vec3(0.0));  // no light and no highlight behind the terminator
#ifdef HAS_PBR
  if (s.model == MODEL_PBR) {
    vec3 f = pbrFactors(s.n, light.l, e, ndotl, s.shininess);
    return Terms(light.radiance * s.kd * (1.0 - s.ks) * f.x,
                 light.radiance * (s.ks * f.y + (1.0 - s.ks) * f.z));
  }
#endif
  float k = ndotl;
  // One pow per light whatever the models in the variant: each model picks its base (SIMD shaders
  // evaluate every model's branch, so separate pows would all be paid).
  float base = 0.0;
#ifdef HAS_PHONG
  if (s.model == MODEL_PHONG) base = dot(2.0 * ndotl * s.n - light.l, e);
#endif
#if defined(HAS_BLINN_PHONG) || defined(HAS_TOON)
  if (s.model != MODEL_PHONG) base = dot(s.n, safeNormalize(light.l + e));
#endif
  float spec = safePow(base, s.shininess);
#ifdef HAS_TOON
  if (s.model == MODEL_TOON) {
    k = ceil(k * s.toonBands) / s.toonBands;
    spec = toonSpecular && spec >= 0.5 ? 1.0 : 0.0;
  }
#endif
  return Terms(light.radiance * s.kd * k, light.radiance * s.ks * spec);
}
