#pragma once
#include "scene/Scene.hpp"

namespace illum::test {

// The double-precision reference of docs/lighting.md's "Animation": the scene's nodes posed at
// time t by its playing clips (sampled with Sampler::sample, which AnimationTest checks against
// values computed by hand), then each skinned or morphed instance's vertices moved in double.
// Returns the scene with those instances as static meshes (no pose, no hierarchy, no clips), which
// every path draws as they are.
Scene referencePosed(const Scene& scene, double t);

}  // namespace illum::test
