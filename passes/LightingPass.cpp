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
  const gl::Framebuffer& target = frame.lightingTarget();
  target.bind();
  glClearNamedFramebufferfv(target.id(), GL_COLOR, 0, &frame.background.r);
  frame.bindGBuffer();
  frame.lights.buffer().bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_LIGHTS);
  const bool count = frame.settings.view == View::LightCount;

  // Depth GREATER against the G-buffer depth skips the background and what lies outside a volume's depth
  // span; a layout that rebuilds positions from depth reads it instead, and the shaders skip the background.
  gl::RenderState state{.depthTest = !frame.targets.layout.positionFromDepth(), .depthFunc = GL_GREATER,
                        .depthWrite = false, .depthClamp = true};
  if (!count) {
    state.apply();
    frame.shaders.program("fullscreen.vert", "ambient.frag").use();
    frame.drawFullscreen();
  }

  const auto& program = frame.shaders.program("light_volume.vert", "lighting.frag",
                                              count ? std::vector<std::string>{"LIGHT_COUNT"} : std::vector<std::string>{});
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
