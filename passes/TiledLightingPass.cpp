#include "passes/TiledLightingPass.hpp"

#include "passes/DeferredLighting.hpp"
#include "shared/bindings.h"

namespace illum {

void TiledLightingPass::declare(const FrameSetup& setup, PassBuilder& io) const {
  declareDeferredLighting(setup, io);
}

void TiledLightingPass::execute(const FrameContext& frame) {
  frame.bindGBuffer();
  frame.bindLights();
  std::vector<std::string> defines = frame.viewDefines();
  defines.push_back(frame.hdrImageFormat().define);
  const auto& program = frame.shaders.compute("lighting_tiled.comp", defines);
  program.use();
  // The projection's diagonal gives the half-angle tangents of a symmetric frustum.
  program.set("uTanHalfFov",
              glm::vec2(1.0f / frame.projection[0][0], 1.0f / frame.projection[1][1]));
  program.set("uSize", glm::vec2(frame.width(), frame.height()));
  program.set("uBackground", glm::vec3(frame.background));
  program.set("uDirectionalCount", frame.lights().directional.count);
  program.set("uLightCount", frame.lights().size());
  frame.bindImage(IMAGE_HDR, resource::kHdr, GL_WRITE_ONLY);
  const auto tiles = [](int pixels) {
    return static_cast<GLuint>((pixels + TILE_SIZE - 1) / TILE_SIZE);
  };
  glDispatchCompute(tiles(frame.width()), tiles(frame.height()), 1);
  // The tone map reads the HDR target next, through a sampler.
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

}  // namespace illum
