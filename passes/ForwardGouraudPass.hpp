#pragma once
#include "render/FrameContext.hpp"

namespace illum {

// scene -> hdr: the same model per vertex, all lights in one loop, the result interpolated (smooth) or
// taken from the provoking vertex (flat). The comparison path of the course's first exercise.
class ForwardGouraudPass {
public:
  void execute(const FrameContext& frame);
};

}  // namespace illum
