#pragma once
#include "render/Renderer.hpp"

#include <deque>
#include <vector>

namespace illum::viewer {

// The panel's Cost graph: the last kHistory frames as columns of their passes stacked in frame
// order, a colour per pass, with a legend of each pass's last and mean time. Drawn with ImGui.
class CostGraph {
public:
  static constexpr std::size_t kHistory = 300;

  void record(std::vector<Renderer::PassTime> passes);  // one frame's
  // At ImGui's cursor, `width` wide; `clock` says how the passes were timed.
  void draw(float width, const char* clock) const;

private:
  std::deque<std::vector<Renderer::PassTime>> history_;
};

}  // namespace illum::viewer
