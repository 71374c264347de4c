#include "passes/ToneMapPass.hpp"

#include "gl/Debug.hpp"
#include "gl/RenderState.hpp"

namespace illum {

void ToneMapPass::execute(const FrameContext& frame) {
  gl::DebugGroup group("ToneMapPass");
  frame.targets.ldrFbo.bind();
  gl::RenderState{}.apply();
  // The HDR target is read and, where a sum overflowed the format, written back saturated.
  glBindImageTexture(0, frame.targets.hdr.id(), 0, GL_FALSE, 0, GL_READ_WRITE, frame.targets.hdr.format());
  const auto hdr = frame.hdrImageFormat();
  const auto& program = frame.shaders.program("fullscreen.vert", "tonemap.frag", {hdr.define});
  program.use();
  program.set("uHdrMax", hdr.largest);
  program.set("uExposure", frame.settings.exposure);
  program.set("uOperator", static_cast<int>(frame.settings.tonemap));
  frame.drawFullscreen();
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
}

}  // namespace illum
