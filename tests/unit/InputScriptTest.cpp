// `illum view --input FILE` (tools/viewer/InputScript): what a script does frame by frame, and the
// clear error, with the file and line, for anything it cannot read.
#include "util/Errors.hpp"
#include "viewer/InputScript.hpp"

#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace illum::viewer {
namespace {

const InputScript::Widgets kWidgets{{"--exposure", {{10, 20}, {110, 40}}},
                                    {"thumbnail:normal", {{0, 0}, {20, 10}}}};

TEST(InputScriptTest, KeysClicksAndDragsFrameByFrame) {
  const auto script = InputScript::parse(
      "# a comment\n3 key F1\n3 key Ctrl+S  # two at once\n5 click thumbnail:normal\n"
      "10 drag --exposure -40\n20 key Shift+G\n21 drop a/with space.gltf\n22 key Ctrl+Shift+S\n"
      "23 wait the flag\n",
      "test.input");
  EXPECT_EQ(script.keysAt(3),
            (std::vector<std::pair<int, int>>{{GLFW_KEY_F1, 0}, {GLFW_KEY_S, GLFW_MOD_CONTROL}}));
  EXPECT_EQ(script.keysAt(20), (std::vector<std::pair<int, int>>{{GLFW_KEY_G, GLFW_MOD_SHIFT}}));
  EXPECT_TRUE(script.keysAt(4).empty());
  EXPECT_EQ(script.dropsAt(21), std::vector<std::string>{"a/with space.gltf"});
  EXPECT_EQ(script.keysAt(22),
            (std::vector<std::pair<int, int>>{{GLFW_KEY_S, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT}}));
  EXPECT_EQ(script.waitAt(23), std::filesystem::path("the flag"));
  EXPECT_EQ(script.lastFrame(), 23);
  const auto keys = InputScript::parse("1 key +\n1 key [\n1 key .", "keys.input");
  EXPECT_EQ(keys.keysAt(1), (std::vector<std::pair<int, int>>{{GLFW_KEY_EQUAL, GLFW_MOD_SHIFT},
                                                              {GLFW_KEY_LEFT_BRACKET, 0},
                                                              {GLFW_KEY_PERIOD, 0}}));
  // A scroll: over the panel's centre, one wheel step pulse.
  const auto wheel = InputScript::parse("4 scroll -3", "scroll.input");
  const InputScript::Widgets panel{{"panel", {{0, 0}, {100, 200}}}};
  EXPECT_EQ(wheel.pointerAt(4, panel)->wheel, 0.0f);
  EXPECT_EQ(wheel.pointerAt(5, panel)->wheel, -3.0f);
  EXPECT_EQ(wheel.pointerAt(5, panel)->position, glm::vec2(50, 100));
  EXPECT_FALSE(wheel.pointerAt(6, panel));
  EXPECT_FALSE(script.waitAt(22));
  EXPECT_FALSE(script.pointerAt(21, kWidgets));
  EXPECT_FALSE(script.pointerAt(4, kWidgets));
  // A click: there, pressed, released.
  const auto at = [&](int f) { return *script.pointerAt(f, kWidgets); };
  EXPECT_EQ(at(5).position, glm::vec2(10, 5));
  EXPECT_FALSE(at(5).down);
  EXPECT_TRUE(at(6).down);
  EXPECT_FALSE(at(7).down);
  EXPECT_FALSE(script.pointerAt(8, kWidgets));
  // A drag: there, pressed, half way, all the way, released.
  EXPECT_EQ(at(10).position, glm::vec2(60, 30));
  EXPECT_FALSE(at(10).down);
  EXPECT_TRUE(at(11).down);
  EXPECT_EQ(at(12).position, glm::vec2(40, 30));
  EXPECT_TRUE(at(12).down);
  EXPECT_EQ(at(13).position, glm::vec2(20, 30));
  EXPECT_TRUE(at(13).down);
  EXPECT_FALSE(at(14).down);
  EXPECT_EQ(at(14).position, glm::vec2(20, 30));
}

TEST(InputScriptTest, WhatItCannotReadIsAnErrorNamingTheLine) {
  const std::pair<const char*, const char*> bad[] = {
      {"1 key F13", "test.input:1: unknown key 'F13'"},
      {"\n-1 key A", "test.input:2: the frame must be"},
      {"1e3 key A", "the frame must be"},
      {"2 jump A", "unknown event 'jump'"},
      {"2 drag --exposure", "drag needs how far"},
      {"2 drag --exposure 1e9", "a drag moves"},
      {"2 key A B", "unexpected 'B'"},
      {"2 click", "expected FRAME key|click|drag|scroll|drop|wait WHAT"},
      {"2 click a\n3 click b", "test.input:2: frames 3-5 overlap the a at frame 2"},
      {"2 drag a 10\n6 scroll 1", "overlap the a at frame 2"},
      {"2 scroll 1e3", "a scroll is [-100, 100] wheel steps"},
      {"2 scroll nan", "a scroll is [-100, 100] wheel steps, not 'nan'"},
      {"2 drag --exposure nan", "a drag moves [-10000, 10000] pixels, not 'nan'"},
      {"2 drag --exposure -inf", "a drag moves"},
  };
  for (const auto& [text, message] : bad) {
    try {
      InputScript::parse(text, "test.input");
      ADD_FAILURE() << text << ": no error";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  const auto script = InputScript::parse("1 click nothing", "test.input");
  EXPECT_THROW(script.pointerAt(1, kWidgets), Error);
  EXPECT_THROW(InputScript::load("/no/such/file.input"), Error);
}

}  // namespace
}  // namespace illum::viewer
