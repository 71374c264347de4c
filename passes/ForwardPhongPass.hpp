#pragma once
#include "render/FrameContext.hpp"

namespace illum {

// scene -> hdr: per-pixel shading of the same formulas, every light in one loop per fragment.
// The reference that proves the deferred image right (and what a beginner would write).
class ForwardPhongPass {
public:
  void execute(const FrameContext& frame);
};

}  // namespace illum
