// The one place where a light's contribution, and the frame's sum of the terms, are formed, for
// every technique: light volumes (lighting.frag), the fullscreen loop (lighting_all.frag), tiles
// (lighting_tiled.comp), clusters (light_batch.glsl), forward (forward_phong.frag), Gouraud
// (gouraud.vert) and blended surfaces (transparent.frag). A lighting feature written here (a
// light's visibility, for shadows) lands in all of them at once; the light-count view's "lit"
// count (reaches) is apart.
// engine/shading/Shading.hpp's lightTerms and unlitRadiance are the same in double precision.
#include "common/frame.glsl"
#include "common/lighting.glsl"
#ifdef HAS_SHADOWS
#include "common/shadows.glsl"
#endif

// One light's diffuse and specular terms at s, as it arrives there: Lk times its visibility V_k
// where the light casts shadows (docs/lighting.md, "Shadows"), looked up only where it lights s.
Terms lightTerms(Surface s, Incident light) {
  Terms t = shade(s, light, frame.options.y != 0);
#ifdef HAS_SHADOWS
  if (light.shadow >= 0 && any(greaterThan(t.diffuse + t.specular, vec3(0.0)))) {
    float v = visibility(s, light.shadow);
    t.diffuse *= v;
    t.specular *= v;
  }
#endif
  return t;
}

// The terms as the frame adds them up: each weighted by the view's switches (the ambient, diffuse
// and specular views show one alone).
vec3 weighted(Terms t) { return frame.terms.z * t.diffuse + frame.terms.w * t.specular; }

// What lights a surface before any light does: its emission and the ambient.
vec3 unlitRadiance(Surface s) {
  return frame.terms.x * s.emissive + frame.terms.y * s.ka * frame.ambient.rgb;
}

// What lights every pixel before any list: emission, ambient and the directional lights
// lights[0, directionalCount) (LightList puts them first).
vec3 unlistedRadiance(Surface s, int directionalCount) {
  vec3 radiance = unlitRadiance(s);
  for (int i = 0; i < directionalCount; ++i) radiance += weighted(lightTerms(s, incident(lights[i], s.p)));
  return radiance;
}
