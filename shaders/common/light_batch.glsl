// Shading a list of point and spot lights a subgroup at a time (GL_ARB_shader_ballot), for the
// clustered pass, whose neighbouring pixels may walk different lists: each invocation fetches one
// light of the batch, then every invocation takes each in turn from its lane. One storage-buffer
// fetch per subgroup of lights instead of one per light; on Mesa 22.3's llvmpipe the broadcast,
// which searches the lanes for an active one, costs about what the fetch did (docs/benchmarks.md,
// "The floor"). Every invocation of the subgroup must run this together: an inactive lane has
// nothing to hand out.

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
