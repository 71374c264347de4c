#include "passes/LightingPass.hpp"

#include "passes/DeferredLighting.hpp"
#include "shared/bindings.h"

namespace illum {

void LightingPass::declare(const FrameSetup& setup, PassBuilder& io) const {
  declareDeferredLighting(setup, io);
}

void LightingPass::execute(const FrameContext& frame) {
  if (!sphere_) {
    sphere_.emplace(unitSphereVolume(kLightSphereSubdivisions));
    cone_.emplace(unitConeVolume(kLightConeSegments));
  }
  gl::RenderState state = beginDeferredLighting(frame);
  if (frame.settings.view != View::LightCount) {
    state.apply();
    frame.shaders.program("fullscreen.vert", "ambient.frag").use();
    frame.drawFullscreen();
  }

  const auto& program =
      frame.shaders.program("light_volume.vert", "lighting.frag", frame.viewDefines());
  program.use();
  state.blend = gl::RenderState::kAdditive;
  state.apply();
  const LightList& lights = frame.lights();
  auto volume = [&](const LightList::Range& range, int kind) {
    program.set("uLightBase", range.first);
    program.set("uVolume", kind);
  };
  if (lights.directional.count > 0) {
    volume(lights.directional, VOLUME_FULLSCREEN);
    frame.drawFullscreen(lights.directional.count);
  }
  state.cull = gl::RenderState::Cull::Front;
  state.apply();
  volume(lights.spheres, VOLUME_SPHERE);
  sphere_->drawInstanced(lights.spheres.count);
  volume(lights.cones, VOLUME_CONE);
  cone_->drawInstanced(lights.cones.count);
}

}  // namespace illum
