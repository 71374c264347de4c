#include "passes/ThumbnailPass.hpp"

#include "passes/DebugViewPass.hpp"

#include <algorithm>

namespace illum {

ThumbnailPass::Tile ThumbnailPass::tile(std::size_t index, int width, int height) {
  const int w = std::max(width / kScale, 1), h = std::max(height / kScale, 1);
  return {static_cast<int>(index) * w, 0, w, h};
}

void ThumbnailPass::declare(const FrameSetup& setup, PassBuilder& io) const {
  for (const auto& c : setup.layout.channels) io.read(resource::gbuffer(c.name));
  io.read(resource::kDepth);
  io.createTexture(resource::kThumbnails, GL_RGBA8);
}

void ThumbnailPass::execute(const FrameContext& frame) {
  frame.target({resource::kThumbnails}).bind();
  gl::RenderState{}.apply();
  frame.bindGBuffer();
  for (std::size_t i = 0; i < kViews.size(); ++i) {
    const Tile t = tile(i, frame.settings.width, frame.settings.height);
    glViewport(t.x, t.y, t.width, t.height);
    drawChannelView(frame, kViews[i], glm::vec2(t.x, t.y), static_cast<float>(kScale));
  }
}

}  // namespace illum
