#pragma once
#include "passes/LightBins.hpp"

namespace illum {

// lights -> lightBins: for each screen tile and depth slice of `bins`, the point and spot lights
// whose sphere reaches into it (the tile's four side planes and the slice's depth span), found
// without the G-buffer (Olsson, Billeter, Assarsson, "Clustered Deferred and Forward Shading",
// HPG 2012). One compute group per tile column.
class LightBinPass : public Pass {
public:
  explicit LightBinPass(const LightBins& bins) : bins_(bins) {}
  const char* name() const override { return "LightBinPass"; }
  void declare(const FrameSetup& setup, PassBuilder& io) const override;
  void execute(const FrameContext& frame) override;

private:
  LightBins bins_;
};

}  // namespace illum
