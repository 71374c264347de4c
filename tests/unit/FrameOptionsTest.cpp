// The frame's options table (tools/illum/FrameOptions): the command line, the viewer's panel and
// its keys change settings through the same rows, so each widget and each key must leave the
// settings exactly as the equivalent command line does. No window needed.
#include "Arguments.hpp"
#include "FrameOptions.hpp"
#include "RenderOptions.hpp"
#include "Usage.hpp"
#include "util/Errors.hpp"
#include "viewer/Controls.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>

namespace illum::cli {
namespace {

using Kind = FrameOption::Kind;

// The settings the command line gives for `options` (flags with "on" stand alone, "off" is absent).
RenderSettings fromCommandLine(const std::vector<Change>& options) {
  std::vector<std::string> args{"scene.gltf"};
  for (const auto& [option, value] : options) {
    if (frameOption(option).kind == Kind::Flag) {
      if (value == "on") args.push_back(option);
    } else {
      args.insert(args.end(), {option, value});
    }
  }
  return frameSettings(parseArguments(args, commandHelp("render")));
}

// What each row's widget offers: every choice, a flag's two states, a slider's ends and middle.
std::vector<std::string> widgetValues(const FrameOption& row) {
  if (row.kind == Kind::Choice) return row.choices;
  if (row.kind == Kind::Flag) return {"on", "off"};
  return {fmt::format("{}", static_cast<float>(row.sliderMin)),
          fmt::format("{}", static_cast<float>(std::sqrt(row.sliderMin * row.sliderMax))),
          fmt::format("{}", static_cast<float>(row.sliderMax))};
}

TEST(FrameOptionsTest, EveryWidgetValueSetsWhatTheCommandLineSets) {
  for (const FrameOption& row : frameOptions())
    for (const std::string& value : widgetValues(row)) {
      SCOPED_TRACE(std::string(row.option) + " " + value);
      RenderSettings panel;
      if (!allowed(row, value, panel)) continue;  // not offered from here
      apply({row.option, value}, panel);
      EXPECT_EQ(panel, fromCommandLine({{row.option, value}}));
      EXPECT_EQ(row.get(panel), value) << "the widget would show another value than it set";
    }
}

TEST(FrameOptionsTest, WhatTheWidgetDisablesTheCommandLineRefuses) {
  RenderSettings forward;
  apply({"--path", "forward"}, forward);
  const FrameOption& view = frameOption("--view");
  int refused = 0;
  for (const std::string& v : view.choices)
    if (!allowed(view, v, forward)) {
      ++refused;
      EXPECT_THROW(fromCommandLine({{"--path", "forward"}, {"--view", v}}), UsageError) << v;
    } else {
      EXPECT_NO_THROW(fromCommandLine({{"--path", "forward"}, {"--view", v}})) << v;
    }
  EXPECT_EQ(refused,
            8);  // albedo, normal, depth, position, material, shadows, shadow-maps, light-count
}

TEST(FrameOptionsTest, TheTableIsTheCommandLinesOptions) {
  // Each row is an option of the commands that take the frame options, with a value as its
  // kind says, and the usage lists its choices (Usage.cpp).
  for (const FrameOption& row : frameOptions()) {
    const auto& help = frameOptionHelp();
    const auto it = std::find_if(help.begin(), help.end(),
                                 [&](const OptionHelp& h) { return h.name == row.option; });
    ASSERT_NE(it, help.end()) << row.option;
    EXPECT_EQ(it->value.empty(), row.kind == Kind::Flag) << row.option;
    if (row.kind == Kind::Choice)
      EXPECT_EQ(it->value.find(row.choices.back()), it->value.size() - row.choices.back().size())
          << row.option;
    for (const char* command : {"render", "view", "info"}) {
      const std::vector<std::string> args = row.kind == Kind::Flag
                                                ? std::vector<std::string>{row.option}
                                                : std::vector<std::string>{row.option, "x"};
      EXPECT_NO_THROW(parseArguments(args, commandHelp(command))) << command << " " << row.option;
    }
  }
  // Values the command line refuses are refused by the row the panel and keys use.
  EXPECT_THROW(apply({"--exposure", "-1"}, *std::make_unique<RenderSettings>()), UsageError);
  EXPECT_THROW(apply({"--cutoff", "2"}, *std::make_unique<RenderSettings>()), UsageError);
  EXPECT_THROW(apply({"--path", "bogus"}, *std::make_unique<RenderSettings>()), UsageError);
  EXPECT_THROW(fromCommandLine({{"--exposure", "-1"}}), UsageError);
  // The shadow knobs' absurd values: a size of 0 or 1e9, a NaN bias, nine cascades.
  for (const auto& [option, value] :
       std::vector<std::pair<std::string, std::string>>{{"--shadow-resolution", "0"},
                                                        {"--shadow-resolution", "1e9"},
                                                        {"--shadow-resolution", "1000"},
                                                        {"--shadow-slope-bias", "nan"},
                                                        {"--shadow-constant-bias", "-1"},
                                                        {"--shadow-normal-offset", "inf"},
                                                        {"--shadow-split", "2"},
                                                        {"--shadow-cascades", "9"},
                                                        {"--shadow-pcf", "2"},
                                                        {"--shadows", "maybe"}})
    EXPECT_THROW(apply({option, value}, *std::make_unique<RenderSettings>()), UsageError)
        << option << " " << value;
  RenderSettings s;
  apply({"--shadow-resolution", "2048"}, s);
  apply({"--shadows", "off"}, s);
  EXPECT_EQ(s.shadows.resolution, 2048);
  EXPECT_FALSE(s.shadows.enabled);
}

TEST(FrameOptionsTest, NextAndPreviousCycleThroughWhatIsAllowed) {
  for (const FrameOption& row : frameOptions()) {
    if (row.kind != Kind::Choice) continue;
    for (const char* path : {"deferred", "gouraud"}) {
      RenderSettings s;
      apply({"--path", path}, s);
      if (row.option == std::string_view("--path")) continue;
      const std::string start = row.get(s);
      const auto offered = std::count_if(row.choices.begin(), row.choices.end(),
                                         [&](const std::string& c) { return allowed(row, c, s); });
      std::vector<std::string> seen;
      for (long i = 0; i < offered; ++i) {
        apply({row.option, "next"}, s);
        seen.push_back(row.get(s));
        EXPECT_TRUE(allowed(row, seen.back(), s)) << row.option << " " << seen.back();
      }
      EXPECT_EQ(row.get(s), start) << row.option << " did not come round";
      std::sort(seen.begin(), seen.end());
      EXPECT_EQ(std::unique(seen.begin(), seen.end()) - seen.begin(), offered) << row.option;
      apply({row.option, "previous"}, s);
      apply({row.option, "next"}, s);
      EXPECT_EQ(row.get(s), start) << row.option;
    }
  }
}

// Each key that changes the frame changes it as the docs' options would on the command line.
TEST(FrameOptionsTest, EveryKeySetsWhatItsOptionsSet) {
  using viewer::Action;
  const std::pair<Action, std::vector<Change>> keys[] = {
      {Action::Gouraud, {{"--path", "gouraud"}}},
      {Action::GouraudFlat, {{"--path", "gouraud-flat"}}},
      {Action::Phong, {{"--path", "deferred"}, {"--model", "phong"}}},
      {Action::BlinnPhong, {{"--path", "deferred"}, {"--model", "blinn-phong"}}},
      {Action::Toon, {{"--path", "deferred"}, {"--model", "toon"}}},
      {Action::ToggleToonSpecular, {{"--no-toon-specular", "on"}}},
      {Action::NextToneMap, {{"--tonemap", "reinhard"}}},
      {Action::NextEdgeFilter, {{"--edge-filter", "fxaa"}}},
      {Action::NextSupersample, {{"--supersample", "2"}}},
      {Action::NextView, {{"--view", "albedo"}}},
      {Action::PreviousView, {{"--view", "light-count"}}},
      {Action::ToggleShadows, {{"--shadows", "off"}}},
  };
  for (const auto& [action, options] : keys) {
    Scene scene;
    viewer::ViewerState state;
    viewer::OrbitCamera camera;
    viewer::apply(action, state, scene, camera);
    EXPECT_EQ(state.settings, fromCommandLine(options)) << "action " << static_cast<int>(action);
  }
  // Every other action leaves the frame's settings alone.
  for (int a = 0; a <= static_cast<int>(Action::Quit); ++a)
    if (std::none_of(std::begin(keys), std::end(keys),
                     [&](const auto& k) { return static_cast<int>(k.first) == a; }))
      EXPECT_TRUE(viewer::changesOf(static_cast<Action>(a)).empty()) << "action " << a;
}

TEST(FrameOptionsTest, ThePanelShowsEachRowsKeys) {
  EXPECT_EQ(viewer::keysForOption("--path"), "1, 2, 3, 4, 5");
  EXPECT_EQ(viewer::keysForOption("--view"), "G, Shift+G");
  EXPECT_EQ(viewer::keysForOption("--no-toon-specular"), "Shift+5");
  EXPECT_EQ(viewer::keysForOption("--hdr"), "");
  EXPECT_EQ(viewer::keysFor(viewer::Action::TogglePanel), "F1");
  EXPECT_EQ(viewer::keysFor(viewer::Action::SaveScene), "Ctrl+S");
}

}  // namespace
}  // namespace illum::cli
