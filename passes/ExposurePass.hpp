#pragma once
#include "frame/FrameContext.hpp"
#include "gl/Buffer.hpp"

#include <optional>

namespace illum {

// Automatic exposure (--exposure auto): the exposure that brings the log-average luminance of the
// frame's lit pixels to the key (docs/lighting.md, "Output"), measured on the GPU in two compute
// dispatches (each work group's sum, then theirs), and moved toward from the last frame's by
// FrameContext::adaptation: the HDR output -> exposure, which the tone map reads.
class ExposurePass : public Pass {
public:
  const char* name() const override { return "ExposurePass"; }
  void declare(const FrameSetup& setup, PassBuilder& io) const override;
  void execute(const FrameContext& frame) override;

  struct Measured {    // the exposure buffer, as std430 lays it out
    float exposure;    // what the tone map applies; 0 before the first frame
    float logAverage;  // of the counted pixels' luminance, natural log
    float counted;     // pixels at least EXPOSURE_DARKEST
    float pad;
  };

private:
  // each work group's sum: scratch within the pass (a few KiB), made inside the context
  std::optional<gl::Buffer> partials_;
};

}  // namespace illum
