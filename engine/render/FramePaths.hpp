#pragma once
#include "frame/FramePlan.hpp"
#include "scene/Scene.hpp"

#include <memory>
#include <vector>

namespace illum {

// One frame as data: its G-buffer layout, its passes in order, and the plan they make. Built
// without a GL context, so `illum info` shows the same frame the renderer runs.
struct Frame {
  FrameNeeds needs;  // what the scene uses, and why (`illum info`)
  GBufferLayout layout;
  Lighting lighting;  // the deferred technique, Auto resolved
  std::vector<std::unique_ptr<Pass>> passes;
  FramePlan plan;
};

Frame buildFrame(const Scene& scene, const RenderSettings& settings);
// point and spot lights, which the volumes and tiles bound
std::size_t boundedLights(const Scene& scene);

}  // namespace illum
