#include "passes/LightBinPass.hpp"

#include "shared/bindings.h"

namespace illum {

void LightBinPass::declare(const FrameSetup& setup, PassBuilder& io) const {
  io.read(resource::kLights);
  io.createBuffer(resource::kLightBins, bins_.bytes(setup.settings.width, setup.settings.height));
  io.createData(resource::kLightBinShape);  // the one place the readers learn it
}

void LightBinPass::execute(const FrameContext& frame) {
  frame.publish(resource::kLightBinShape, bins_);
  frame.bindLights();
  const auto& program = frame.shaders.compute("light_bins.comp", bins_.defines());
  program.use();
  bins_.bind(frame, program);
  program.set("uDirectionalCount", frame.lights().directional.count);
  program.set("uLightCount", frame.lights().size());
  glDispatchCompute(static_cast<GLuint>(bins_.columns(frame.width())),
                    static_cast<GLuint>(bins_.rows(frame.height())), 1);
  // The lighting pass reads the lists next.
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
}

}  // namespace illum
