#include "passes/SceneDraw.hpp"

namespace illum {

void drawScene(const FrameContext& frame, const gl::Program& program) {
  for (const DrawQueue queue : {DrawQueue::Opaque, DrawQueue::Mask})
    frame.scene().draw(program, frame.view, queue, frame.settings.modelViewNormals);
}

}  // namespace illum
