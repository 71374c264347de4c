// Shading a list of point and spot lights a subgroup at a time (GL_ARB_shader_ballot): each
// invocation fetches one light of the batch, then every invocation takes each in turn from its
// lane. One storage-buffer fetch per subgroup of lights instead of one per light: llvmpipe gathers a
// per-invocation fetch lane by lane, a broadcast is a register move. Every invocation of the
// subgroup must run this together: an inactive lane has nothing to hand out.

#include "common/light_terms.glsl"

GpuLight fromLane(GpuLight light, uint lane) {
  GpuLight l;
  l.positionRange = readInvocationARB(light.positionRange, lane);
  l.radiance = readInvocationARB(light.radiance, lane);
#ifdef HAS_SPOT
  l.directionType = readInvocationARB(light.directionType, lane);
  l.spot = readInvocationARB(light.spot, lane);
#endif
  return l;
}

// Adds the batch's first `lanes` lights to the radiance at s (and the pairs they reach to lit)
// where `applies`.
void shadeBatch(Surface s, GpuLight mine, uint lanes, bool applies, inout vec3 radiance,
                inout float lit) {
  for (uint lane = 0u; lane < lanes; ++lane) {
    Incident light = incidentPunctual(fromLane(mine, lane), s.p);
    Terms t = lightTerms(s, light);
    if (!applies) continue;
    if (reaches(light)) lit += 1.0;
    radiance += weighted(t);
  }
}

// What lights every pixel before any list: emission, ambient and the directional lights
// lights[0, directionalCount) (LightList puts them first).
vec3 unlistedRadiance(Surface s, int directionalCount) {
  vec3 radiance = unlitRadiance(s);
  for (int i = 0; i < directionalCount; ++i) radiance += weighted(lightTerms(s, incident(lights[i], s.p)));
  return radiance;
}
