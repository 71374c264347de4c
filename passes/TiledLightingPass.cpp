#include "passes/TiledLightingPass.hpp"

#include "gl/Debug.hpp"


namespace illum {

void TiledLightingPass::execute(const FrameContext& frame) {
  gl::DebugGroup group("TiledLightingPass");
  frame.bindGBuffer();
  frame.lights.buffer().bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_LIGHTS);
  std::vector<std::string> defines = frame.viewDefines();
  defines.push_back(frame.hdrImageFormat().define);
  const auto& program = frame.shaders.compute("lighting_tiled.comp", defines);
  program.use();
  // The projection's diagonal gives the half-angle tangents of a symmetric frustum.
  program.set("uTanHalfFov", glm::vec2(1.0f / frame.projection[0][0], 1.0f / frame.projection[1][1]));
  program.set("uSize", glm::vec2(frame.targets.width, frame.targets.height));
  program.set("uBackground", glm::vec3(frame.background));
  program.set("uLightCount", frame.lights.size());
  glBindImageTexture(0, frame.targets.hdr.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, frame.targets.hdr.format());
  glDispatchCompute(static_cast<GLuint>((frame.targets.width + 15) / 16), static_cast<GLuint>((frame.targets.height + 15) / 16), 1);
  // The tone map reads the HDR target next, through a sampler.
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

}  // namespace illum
