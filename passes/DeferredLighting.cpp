#include "passes/DeferredLighting.hpp"

#include "shared/bindings.h"

namespace illum {

void declareDeferredLighting(const FrameSetup& setup, PassBuilder& io) {
  for (const auto& c : setup.layout.channels) io.read(resource::gbuffer(c.name));
  io.read(resource::kDepth);
  io.readLights();
  io.createTexture(resource::kHdr, setup.settings.hdrFormat);
}

gl::RenderState beginDeferredLighting(const FrameContext& frame) {
  const bool depthTest = !frame.layout.positionFromDepth();
  const gl::Framebuffer& target =
      frame.target({resource::kHdr}, depthTest ? resource::kDepth : std::string());
  target.bind();
  glClearNamedFramebufferfv(target.id(), GL_COLOR, 0, &frame.background.r);
  frame.bindGBuffer();
  frame.bindLights();
  return {.depthTest = depthTest, .depthFunc = GL_GREATER, .depthWrite = false, .depthClamp = true};
}

void dispatchComputeLighting(const FrameContext& frame, const std::string& shader,
                             const LightBins& bins) {
  frame.bindGBuffer();
  frame.bindLights();
  std::vector<std::string> defines = frame.viewDefines();
  defines.push_back(frame.hdrImageFormat().define);
  for (auto& d : bins.defines()) defines.push_back(std::move(d));
  const auto& program = frame.shaders.compute(shader, defines);
  program.use();
  bins.bind(frame, program);
  program.set("uBackground", glm::vec3(frame.background));
  program.set("uDirectionalCount", frame.lights().directional.count);
  program.set("uLightCount", frame.lights().size());
  frame.bindImage(IMAGE_HDR, resource::kHdr, GL_WRITE_ONLY);
  const auto tiles = [](int pixels) {
    return static_cast<GLuint>((pixels + TILE_SIZE - 1) / TILE_SIZE);
  };
  glDispatchCompute(tiles(frame.width()), tiles(frame.height()), 1);
  // Next the HDR target is blended onto as an attachment (TransparentPass), loaded as an image or
  // read through a sampler (the tone map and debug view).
  glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                  GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

}  // namespace illum
