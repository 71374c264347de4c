#pragma once
#include "frame/RenderSettings.hpp"

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace illum::cli {

// The frame's settings as one table. Each row is a command-line option and what it accepts; the
// viewer's panel draws one widget per row and its keys name rows. The command line, the panel and
// the keys change settings only through a row's set(), so the three cannot drift apart.
struct FrameOption {
  enum class Kind { Choice, Number, Flag };
  const char* option;  // "--path"
  const char* label;   // the panel's
  Kind kind;
  std::vector<std::string> choices;         // Choice: as the command line spells them
  double min = 0.0, max = 0.0;              // Number: what the command line accepts
  double sliderMin = 0.0, sliderMax = 0.0;  // Number: the panel's (logarithmic) slider
  // The value as the command line spells it (a Flag: "on" when the flag is given).
  std::function<std::string(const RenderSettings&)> get;
  // Throws UsageError for a value the command line refuses.
  std::function<void(RenderSettings&, const std::string&)> set;
  // Number: the panel drags it in stops (powers of two), kStopsPerPixel a pixel, between the
  // slider's ends, where a slider over its range would be too steep to aim.
  bool stops = false;
  // Number: a word the row accepts besides numbers ("auto"), which the panel offers as a checkbox
  const char* word = nullptr;
};
inline constexpr float kStopsPerPixel = 1.0f / 50.0f;

const std::vector<FrameOption>& frameOptions();
const FrameOption& frameOption(std::string_view option);  // throws std::out_of_range

// What a widget or a key does: a row's new value, or "next" / "previous" (a choice row's neighbour
// that the settings allow) or "toggle" (a flag).
struct Change {
  std::string option, value;
};
// Whether `choice` of `row` may be chosen with these settings (G-buffer views need the deferred
// path).
bool allowed(const FrameOption& row, const std::string& choice, const RenderSettings& s);
// Applies the change; leaving the deferred path leaves a G-buffer view for the final image.
void apply(const Change& change, RenderSettings& s);

}  // namespace illum::cli
