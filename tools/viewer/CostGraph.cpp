#include "CostGraph.hpp"

#include <imgui.h>
#include <algorithm>
#include <cmath>
#include <functional>
#include <string_view>

namespace illum::viewer {

namespace {

ImU32 passColour(const char* pass) {
  static const ImU32 kPalette[] = {IM_COL32(230, 159, 0, 255),   IM_COL32(86, 180, 233, 255),
                                   IM_COL32(0, 158, 115, 255),   IM_COL32(240, 228, 66, 255),
                                   IM_COL32(0, 114, 178, 255),   IM_COL32(213, 94, 0, 255),
                                   IM_COL32(204, 121, 167, 255), IM_COL32(200, 200, 200, 255)};
  return kPalette[std::hash<std::string_view>{}(pass) % std::size(kPalette)];
}

}  // namespace

void CostGraph::record(std::vector<Renderer::PassTime> passes) {
  history_.push_back(std::move(passes));
  while (history_.size() > kHistory) history_.pop_front();
}

void CostGraph::draw(float width, const char* clock) const {
  // The graph: a column a frame, its passes stacked in frame order, scaled to the slower frames
  // but not to the first (which compiles the shaders).
  std::vector<double> totals;
  for (const auto& frame : history_) {
    double sum = 0.0;
    for (const auto& p : frame) sum += p.ms;
    totals.push_back(sum);
  }
  double top = 1.0;
  if (!totals.empty()) {
    auto at = totals.begin() + static_cast<std::ptrdiff_t>(totals.size() * 9 / 10);
    std::nth_element(totals.begin(), at, totals.end());
    top = std::max(top, *at * 1.25);
  }
  top = std::exp2(std::ceil(std::log2(top)));
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 size(width, 70.0f);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y),
                      IM_COL32(20, 20, 20, 255));
  const float column = size.x / static_cast<float>(kHistory);
  for (std::size_t i = 0; i < history_.size(); ++i) {
    const float x = origin.x + column * static_cast<float>(kHistory - history_.size() + i);
    float y = origin.y + size.y;
    for (const auto& p : history_[i]) {
      const float h = std::min(static_cast<float>(p.ms / top) * size.y, y - origin.y);
      draw->AddRectFilled(ImVec2(x, y - h), ImVec2(x + std::max(column, 1.0f), y),
                          passColour(p.pass));
      y -= h;
    }
  }
  ImGui::Dummy(size);
  ImGui::TextDisabled("%.0f ms at the top; %s", top, clock);
  if (!history_.empty()) {
    double total = 0.0;
    for (const auto& p : history_.back()) {
      double mean = 0.0;
      std::size_t n = 0;
      for (const auto& frame : history_)
        for (const auto& q : frame)
          if (std::string_view(q.pass) == p.pass) mean += q.ms, ++n;
      const ImVec2 at = ImGui::GetCursorScreenPos();
      draw->AddRectFilled(ImVec2(at.x, at.y + 3), ImVec2(at.x + 10, at.y + 13), passColour(p.pass));
      ImGui::Dummy(ImVec2(12, 0));
      ImGui::SameLine();
      ImGui::Text("%-20s %6.1f ms, mean %.1f", p.pass, p.ms, n ? mean / n : 0.0);
      total += p.ms;
    }
    ImGui::Text("frame %.2f ms", total);
  }
}

}  // namespace illum::viewer
