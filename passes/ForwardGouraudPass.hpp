#pragma once
#include "frame/FrameContext.hpp"

namespace illum {

// scene + lights -> hdr: the same model per vertex, all lights in one loop, the result interpolated
// (smooth) or taken from the provoking vertex (flat). The comparison path of the course's first
// exercise.
class ForwardGouraudPass : public Pass {
public:
  const char* name() const override { return "ForwardGouraudPass"; }
  void declare(const FrameSetup& setup, PassBuilder& io) const override;
  void execute(const FrameContext& frame) override;
};

}  // namespace illum
