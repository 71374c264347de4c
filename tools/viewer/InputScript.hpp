#pragma once
#include <filesystem>
#include <glm/vec2.hpp>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace illum::viewer {

// Synthetic input for `illum view --input FILE` (tests, demos): one event a line, at a frame,
//   12 key F1                  a key as GLFW delivers it (Shift+G, Ctrl+S, F12, 5, Tab, Left)
//   20 click thumbnail:normal  the left button pressed and released on a panel widget
//   30 drag --exposure 40      pressed on a widget, moved 40 pixels right, released
//   35 scroll -3               the mouse wheel over the panel, 3 steps down (to widgets below)
//   40 drop models/Duck.gltf   a file dropped onto the window (the rest of the line)
//   50 wait ready.flag         frame 50 waits, the window running, until the file exists (a
//                              minute at most): for a test that edits files under a running viewer
// Widgets are named as the panel names them (Panel.hpp); their rectangles come from the frame
// before. Pointer events may not overlap (a click takes 3 frames, a drag 5, a scroll 2). '#' starts
// a comment.
class InputScript {
public:
  struct Rect {
    glm::vec2 min, max;
  };
  using Widgets = std::map<std::string, Rect>;
  struct Pointer {
    glm::vec2 position;
    bool down;
    float wheel = 0.0f;  // mouse-wheel steps (positive: the panel scrolls up)
  };

  // Throws Error naming the file (and line) for anything it cannot read.
  static InputScript load(const std::filesystem::path& file);
  static InputScript parse(std::string_view text, const std::string& name);

  // The keys pressed at `frame`: GLFW key codes and modifier bits.
  std::vector<std::pair<int, int>> keysAt(int frame) const;
  std::vector<std::string> dropsAt(int frame) const;             // files dropped at `frame`
  std::optional<std::filesystem::path> waitAt(int frame) const;  // the file `frame` waits for
  int lastFrame() const;                                         // of the last event (-1 for none)
  // Where the script puts the pointer at `frame`, and whether its button is down; nullopt where it
  // leaves the pointer alone. Throws Error for a widget that `widgets` does not have.
  std::optional<Pointer> pointerAt(int frame, const Widgets& widgets) const;

private:
  struct Event {
    int frame;
    enum class Kind { Key, Click, Drag, Scroll, Drop, Wait } kind;
    std::string widget;
    int key = 0, mods = 0;
    float dx = 0.0f;            // a drag's pixels, a scroll's steps
    int pointerFrames() const;  // how long it holds the pointer (0: it does not use it)
  };
  std::string name_;
  std::vector<Event> events_;
  mutable glm::vec2 dragFrom_{0.0f};  // the dragged widget's centre as the drag began
};

}  // namespace illum::viewer
