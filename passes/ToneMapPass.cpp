#include "passes/ToneMapPass.hpp"

#include "shared/bindings.h"

namespace illum {

void ToneMapPass::declare(const FrameSetup& setup, PassBuilder& io) const {
  const std::string& hdr = resource::hdrOutput(setup.settings.supersample);
  io.read(hdr);
  io.write(hdr);
  if (setup.settings.autoExposure) io.read(resource::kExposure);
  io.createTexture(resource::kLdr, GL_RGBA8, Extent::fraction(1.0 / setup.settings.supersample));
}

void ToneMapPass::execute(const FrameContext& frame) {
  frame.target({resource::kLdr}).bind();
  gl::RenderState{}.apply();
  frame.bindImage(IMAGE_HDR, resource::hdrOutput(frame.settings.supersample), GL_READ_WRITE);
  const auto hdr = frame.hdrImageFormat();
  // the operator compiled in: llvmpipe would evaluate every operator's code at every pixel
  std::vector<std::string> defines{
      hdr.define, "TONE_MAP " + std::to_string(static_cast<int>(frame.settings.tonemap))};
  if (frame.settings.autoExposure) {
    defines.push_back("AUTO_EXPOSURE");
    frame.buffer(resource::kExposure).bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_EXPOSURE);
  }
  const auto& program = frame.shaders.program("fullscreen.vert", "tonemap.frag", defines);
  program.use();
  program.set("uHdrMax", hdr.largest);
  if (!frame.settings.autoExposure) program.set("uExposure", frame.settings.exposure);
  frame.drawFullscreen();
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT |
                  GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
}

}  // namespace illum
