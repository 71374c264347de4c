#pragma once
#include "frame/FrameContext.hpp"

namespace illum {

// scene -> gbuffer.{albedo, normal, specular, ambient, emissive, position} (the layout's channels)
// + depth.
class GBufferPass : public Pass {
public:
  const char* name() const override { return "GBufferPass"; }
  void declare(const FrameSetup& setup, PassBuilder& io) const override;
  void execute(const FrameContext& frame) override;
};

}  // namespace illum
