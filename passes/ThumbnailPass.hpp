#pragma once
#include "frame/FrameContext.hpp"

#include <array>

namespace illum {

// gbuffer -> thumbnails: every channel view, a sixth of the output's size, side by side along the
// bottom of one RGBA8 target (the viewer's G-buffer strip; only in a frame that asks for it with
// RenderSettings::thumbnails).
class ThumbnailPass : public Pass {
public:
  static constexpr std::array<View, 5> kViews{View::Albedo, View::Normal, View::Depth,
                                              View::Position, View::Material};
  static constexpr int kScale = 6;  // output pixels per thumbnail pixel
  struct Tile {
    int x, y, width, height;  // in the target, GL's origin at the bottom left
  };
  static Tile tile(std::size_t index, int width, int height);

  const char* name() const override { return "ThumbnailPass"; }
  void declare(const FrameSetup& setup, PassBuilder& io) const override;
  void execute(const FrameContext& frame) override;
};

}  // namespace illum
