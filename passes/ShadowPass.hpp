#pragma once
#include "frame/FrameContext.hpp"
#include "gl/Texture.hpp"
#include "shared/light_data.h"

#include <optional>
#include <vector>

namespace illum {

// Where each shadow map looks from: the light's view and projection (what the map is drawn with)
// and the GpuShadowMap the lighting shaders look it up with.
struct ShadowView {
  DrawView draw;
  gpu::GpuShadowMap map;
  bool orthographic;
};

// One view per layer of `shadows`, for this frame's camera (view, projection) over a scene of
// world bounds `scene` (docs/lighting.md, "Shadows"):
// - a directional light's cascades split the camera's depth span over the scene between evenly
//   and logarithmically (ShadowSettings::split); each is an orthographic map around the bounding
//   sphere of its slice of the view frustum, its size fixed and its origin snapped to whole texels
//   in a world-fixed light frame, so a moving camera does not make its edges crawl;
// - a spot's map is a perspective view down its cone; a point light's (or a wide spot's) six are
//   the faces of a cube along the world axes, each a little over 90 degrees so the filter kernel
//   has texels at a face's edge.
// Every map's depth spans the whole scene along the light, so every caster is in it.
std::vector<ShadowView> shadowViews(const ShadowLayout& shadows, const ShadowSettings& settings,
                                    const LightList& lights, const glm::mat4& projection,
                                    const Bounds& scene);

// scene, lights -> shadowMaps, shadowMaps.views: a depth map per layer of the frame's
// ShadowLayout, drawn from each casting light with the depth-only program (both sides of every
// opaque and alpha-mask triangle, BLEND surfaces cast none), and the views that look them up.
// The lighting passes read both where present (PassBuilder::readLights).
class ShadowPass : public Pass {
public:
  const char* name() const override { return "ShadowPass"; }
  void declare(const FrameSetup& setup, PassBuilder& io) const override;
  void execute(const FrameContext& frame) override;

private:
  // The lookups' depth-compare sampler, made once and bound to UNIT_SHADOW_MAPS, which only the
  // maps use.
  std::optional<gl::Sampler> compare_;
};

}  // namespace illum
