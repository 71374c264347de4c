#pragma once
#include "render/FrameContext.hpp"

namespace illum {

// Scene geometry -> gbuffer.{albedo, normal, specular, ambient, emissive, position} + depth.
class GBufferPass {
public:
  void execute(const FrameContext& frame);
};

}  // namespace illum
