#pragma once
#include "frame/FrameContext.hpp"

namespace illum {

// scene + lights -> hdr: per-pixel shading of the same formulas, every light in one loop per
// fragment. The reference that proves the deferred image right (and what a beginner would write).
class ForwardPhongPass : public Pass {
public:
  const char* name() const override { return "ForwardPhongPass"; }
  void declare(const FrameSetup& setup, PassBuilder& io) const override;
  void execute(const FrameContext& frame) override;
};

}  // namespace illum
