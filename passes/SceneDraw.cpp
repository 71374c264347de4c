#include "passes/SceneDraw.hpp"

namespace illum {

DrawView cameraView(const FrameContext& frame) { return {frame.view, frame.projection}; }

void drawScene(const FrameContext& frame, const gl::Program& program) {
  for (const DrawQueue queue : {DrawQueue::Opaque, DrawQueue::Mask})
    frame.scene().draw(program, cameraView(frame), queue,
                       {.modelViewNormals = frame.settings.modelViewNormals});
}

}  // namespace illum
