#include "passes/LightingPass.hpp"

#include "gl/Debug.hpp"
#include "gl/RenderState.hpp"

namespace illum {

namespace {
constexpr int kFullscreen = 0, kSphere = 1, kCone = 2;  // VOLUME_* in light_volume.vert
}

LightingPass::LightingPass() : sphere_(unitSphereVolume(kLightSphereSubdivisions)), cone_(unitConeVolume(kLightConeSegments)) {}

void LightingPass::execute(const FrameContext& frame) {
  gl::DebugGroup group("LightingPass");
  gl::RenderState state = frame.beginLighting();
  if (frame.settings.view != View::LightCount) {
    state.apply();
    frame.shaders.program("fullscreen.vert", "ambient.frag").use();
    frame.drawFullscreen();
  }

  const auto& program = frame.shaders.program("light_volume.vert", "lighting.frag", frame.viewDefines());
  program.use();
  state.additiveBlend = true;
  state.apply();
  auto volume = [&](const LightList::Range& range, int kind) {
    program.set("uLightBase", range.first);
    program.set("uVolume", kind);
  };
  if (frame.lights.directional.count > 0) {
    volume(frame.lights.directional, kFullscreen);
    frame.drawFullscreen(frame.lights.directional.count);
  }
  state.cull = gl::RenderState::Cull::Front;
  state.apply();
  volume(frame.lights.spheres, kSphere);
  sphere_.drawInstanced(frame.lights.spheres.count);
  volume(frame.lights.cones, kCone);
  cone_.drawInstanced(frame.lights.cones.count);
}

}  // namespace illum
