#include "passes/TransparentPass.hpp"

#include "passes/SceneDraw.hpp"

namespace illum {

void TransparentPass::declare(const FrameSetup&, PassBuilder& io) const {
  io.read(resource::kScene);
  io.readLights();
  io.read(resource::kDepth);
  // A frame that bins its lights (tiled, clustered) gives each fragment its bin's list.
  io.readIfPresent(resource::kLightBins);
  io.readIfPresent(resource::kLightBinShape);
  io.write(resource::kHdr);
}

void TransparentPass::execute(const FrameContext& frame) {
  const gl::Framebuffer& target = frame.target({resource::kHdr}, resource::kDepth);
  target.bind();
  gl::RenderState{.depthTest = true,
                  .depthFunc = GL_LESS,
                  .depthWrite = false,
                  .cull = gl::RenderState::Cull::Back,
                  .blend = gl::RenderState::kPremultipliedOver}
      .apply();
  frame.bindLights();
  const LightBins* bins = frame.has(resource::kLightBins) && frame.has(resource::kLightBinShape)
                              ? &frame.data<LightBins>(resource::kLightBinShape)
                              : nullptr;
  std::vector<std::string> defines;
  if (bins) {
    defines = bins->defines();
    defines.push_back("LIGHT_BINS");
  }
  const gl::Program& program = frame.shaders.program("mesh.vert", "transparent.frag", defines);
  if (bins) bins->bind(frame, program);
  program.set("uDirectionalCount", frame.lights().directional.count);
  program.set("uLightCount", frame.lights().size());
  frame.scene().draw(program, cameraView(frame), DrawQueue::Blend,
                     {.modelViewNormals = frame.settings.modelViewNormals});
}

}  // namespace illum
