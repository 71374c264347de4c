#include "passes/ExposurePass.hpp"

#include "shared/bindings.h"

namespace illum {

namespace {

int groups(int pixels) { return (pixels + EXPOSURE_GROUP - 1) / EXPOSURE_GROUP; }

}  // namespace

void ExposurePass::declare(const FrameSetup& setup, PassBuilder& io) const {
  io.read(resource::hdrOutput(setup.settings.supersample));
  io.createBuffer(resource::kExposure, sizeof(Measured));
}

void ExposurePass::execute(const FrameContext& frame) {
  const gl::Texture& hdr = frame.texture(resource::hdrOutput(frame.settings.supersample));
  hdr.bind(UNIT_HDR);
  const int columns = groups(hdr.width()), rows = groups(hdr.height());
  const std::size_t bytes = static_cast<std::size_t>(columns) * rows * 2 * sizeof(float);
  if (!partials_) partials_.emplace();
  if (partials_->size() != bytes) partials_->upload(nullptr, bytes);
  partials_->bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_EXPOSURE_PARTIALS);
  frame.buffer(resource::kExposure).bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_EXPOSURE);
  const auto hdrMax = frame.hdrImageFormat().largest;
  const auto& sum = frame.shaders.compute("exposure_sum.comp");
  sum.use();
  sum.set("uHdrMax", hdrMax);
  glDispatchCompute(static_cast<GLuint>(columns), static_cast<GLuint>(rows), 1);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  const auto& measure = frame.shaders.compute("exposure_measure.comp");
  measure.use();
  measure.set("uPartials", columns * rows);
  measure.set("uKey", frame.settings.exposureKey);
  measure.set("uAdaptation", frame.adaptation);
  glDispatchCompute(1, 1, 1);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

}  // namespace illum
