#include "InputScript.hpp"

#include "scene/InputFile.hpp"
#include "util/Errors.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstring>
#include <sstream>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace illum::viewer {

namespace {

constexpr int kMaxEvents = 10000;
constexpr int kMaxFrame = 1000000;
// A click: move there, press, release, one frame each. A drag: move, press, half way, all the way,
// release.
constexpr int kClickFrames = 3, kDragFrames = 5, kScrollFrames = 2;

std::optional<int> keyCode(const std::string& name) {
  if (name.size() == 1 && name[0] >= 'A' && name[0] <= 'Z') return GLFW_KEY_A + (name[0] - 'A');
  if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
  static const std::pair<const char*, int> kPunctuation[] = {
      {"=", GLFW_KEY_EQUAL},         {"-", GLFW_KEY_MINUS},     {"[", GLFW_KEY_LEFT_BRACKET},
      {"]", GLFW_KEY_RIGHT_BRACKET}, {";", GLFW_KEY_SEMICOLON}, {"'", GLFW_KEY_APOSTROPHE},
      {",", GLFW_KEY_COMMA},         {".", GLFW_KEY_PERIOD}};
  for (const auto& [n, code] : kPunctuation)
    if (name == n) return code;
  static const std::pair<const char*, int> kNamed[] = {
      {"Tab", GLFW_KEY_TAB},        {"Esc", GLFW_KEY_ESCAPE},
      {"Left", GLFW_KEY_LEFT},      {"Right", GLFW_KEY_RIGHT},
      {"Up", GLFW_KEY_UP},          {"Down", GLFW_KEY_DOWN},
      {"PageUp", GLFW_KEY_PAGE_UP}, {"PageDown", GLFW_KEY_PAGE_DOWN}};
  for (const auto& [n, code] : kNamed)
    if (name == n) return code;
  if (name.size() >= 2 && name.size() <= 3 && name[0] == 'F') {
    int n = 0;
    const auto [p, ec] = std::from_chars(name.data() + 1, name.data() + name.size(), n);
    if (ec == std::errc() && p == name.data() + name.size() && n >= 1 && n <= 12)
      return GLFW_KEY_F1 + n - 1;
  }
  return std::nullopt;
}

}  // namespace

InputScript InputScript::load(const std::filesystem::path& file) {
  return parse(readInputFile(file, 1 << 20), file.string());
}

InputScript InputScript::parse(std::string_view text, const std::string& name) {
  InputScript script;
  script.name_ = name;
  std::istringstream in{std::string(text)};
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const auto fail = [&](const std::string& why) {
      throw Error(fmt::format("{}:{}: {}", name, n, why));
    };
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string frame, verb, target, extra;
    if (!(words >> frame)) continue;
    if (!(words >> verb >> target)) fail("expected FRAME key|click|drag|scroll|drop|wait WHAT");
    Event e{0, Event::Kind::Key, target};
    const auto [p, ec] = std::from_chars(frame.data(), frame.data() + frame.size(), e.frame);
    if (ec != std::errc() || p != frame.data() + frame.size() || e.frame < 0 || e.frame > kMaxFrame)
      fail(fmt::format("the frame must be a whole number in [0, {}], not '{}'", kMaxFrame, frame));
    if (verb == "key") {
      std::string key = target;
      for (bool more = true; more;) {  // modifiers in any order
        more = false;
        for (const auto& [prefix, bit] :
             {std::pair{"Shift+", GLFW_MOD_SHIFT}, {"Ctrl+", GLFW_MOD_CONTROL}})
          if (key.rfind(prefix, 0) == 0)
            key = key.substr(std::strlen(prefix)), e.mods |= bit, more = true;
      }
      if (key == "+") key = "=", e.mods |= GLFW_MOD_SHIFT;  // as a US keyboard types it
      const auto code = keyCode(key);
      if (!code)
        fail("unknown key " + excerpt(target) +
             " (A-Z, 0-9, F1-F12, Tab, Esc, arrows, PageUp/Down, + = - [ ] ; ' , ., with "
             "Shift+ or Ctrl+)");
      e.key = *code;
    } else if (verb == "drop" || verb == "wait") {  // a path: the rest of the line
      e.kind = verb == "drop" ? Event::Kind::Drop : Event::Kind::Wait;
      std::string rest;
      std::getline(words, rest);
      e.widget += rest;
      while (!e.widget.empty() && std::isspace(static_cast<unsigned char>(e.widget.back())))
        e.widget.pop_back();
    } else if (verb == "scroll") {
      e.kind = Event::Kind::Scroll;
      double v = 0;
      const auto [q, ec2] = std::from_chars(target.data(), target.data() + target.size(), v);
      if (ec2 != std::errc() || q != target.data() + target.size() || !(v >= -100 && v <= 100))
        fail("a scroll is [-100, 100] wheel steps, not " + excerpt(target));
      e.dx = static_cast<float>(v);
      e.widget = "panel";
    } else if (verb == "click") {
      e.kind = Event::Kind::Click;
    } else if (verb == "drag") {
      e.kind = Event::Kind::Drag;
      std::string dx;
      if (!(words >> dx)) fail("drag needs how far: FRAME drag WIDGET DX");
      double v = 0;
      const auto [q, ec2] = std::from_chars(dx.data(), dx.data() + dx.size(), v);
      if (ec2 != std::errc() || q != dx.data() + dx.size() || !(v >= -1e4 && v <= 1e4))  // no NaN
        fail("a drag moves [-10000, 10000] pixels, not " + excerpt(dx));
      e.dx = static_cast<float>(v);
    } else {
      fail("unknown event " + excerpt(verb) + " (key, click, drag, scroll, drop, wait)");
    }
    if (words >> extra) fail("unexpected " + excerpt(extra));
    if (script.events_.size() >= kMaxEvents) fail(fmt::format("over {} events", kMaxEvents));
    if (const int frames = e.pointerFrames()) {  // one pointer, one gesture at a time
      for (const auto& other : script.events_)
        if (const int f = other.pointerFrames();
            f && e.frame < other.frame + f && other.frame < e.frame + frames)
          fail(
              fmt::format("frames {}-{} overlap the {} at frame {} (a click takes {} frames, a "
                          "drag {}, a scroll {})",
                          e.frame, e.frame + frames - 1, other.widget, other.frame, kClickFrames,
                          kDragFrames, kScrollFrames));
    }
    script.events_.push_back(std::move(e));
  }
  return script;
}

std::vector<std::pair<int, int>> InputScript::keysAt(int frame) const {
  std::vector<std::pair<int, int>> keys;
  for (const auto& e : events_)
    if (e.kind == Event::Kind::Key && e.frame == frame) keys.emplace_back(e.key, e.mods);
  return keys;
}

std::vector<std::string> InputScript::dropsAt(int frame) const {
  std::vector<std::string> files;
  for (const auto& e : events_)
    if (e.kind == Event::Kind::Drop && e.frame == frame) files.push_back(e.widget);
  return files;
}

std::optional<std::filesystem::path> InputScript::waitAt(int frame) const {
  for (const auto& e : events_)
    if (e.kind == Event::Kind::Wait && e.frame == frame) return e.widget;
  return std::nullopt;
}

int InputScript::Event::pointerFrames() const {
  return kind == Kind::Click    ? kClickFrames
         : kind == Kind::Drag   ? kDragFrames
         : kind == Kind::Scroll ? kScrollFrames
                                : 0;
}

int InputScript::lastFrame() const {
  int last = -1;
  for (const auto& e : events_) last = std::max(last, e.frame);
  return last;
}

std::optional<InputScript::Pointer> InputScript::pointerAt(int frame,
                                                           const Widgets& widgets) const {
  for (const auto& e : events_) {
    const int step = frame - e.frame;
    if (step < 0 || step >= e.pointerFrames()) continue;
    const auto it = widgets.find(e.widget);
    if (it == widgets.end())
      throw Error(
          fmt::format("{}: frame {}: the panel shows no widget '{}' (hidden, or scrolled "
                      "out of the window: scroll to it)",
                      name_, e.frame, e.widget));
    const glm::vec2 centre = (it->second.min + it->second.max) * 0.5f;
    if (e.kind == Event::Kind::Click) return Pointer{centre, step == 1};
    if (e.kind == Event::Kind::Scroll) return Pointer{centre, false, step == 1 ? e.dx : 0.0f};
    // from where the widget was as the drag began: the panel's edge moves with it
    if (step == 0) dragFrom_ = centre;
    const float moved = step <= 1 ? 0.0f : step == 2 ? 0.5f : 1.0f;
    return Pointer{dragFrom_ + glm::vec2(e.dx * moved, 0.0f), step >= 1 && step <= 3};
  }
  return std::nullopt;
}

}  // namespace illum::viewer
