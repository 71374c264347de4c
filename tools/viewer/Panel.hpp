#pragma once
#include "Controls.hpp"
#include "CostGraph.hpp"
#include "InputScript.hpp"
#include "bench/Bench.hpp"
#include "render/Renderer.hpp"

#include <map>
#include <optional>
#include <string>

struct GLFWwindow;

namespace illum::viewer {

// What the Files section shows.
struct FilesStatus {
  std::string source;       // the scene shown
  std::size_t watched = 0;  // files that reload it (or the shaders) when they change
  std::string message;      // the last reload or save, or why it failed
  bool error = false;
};

// The viewer's Dear ImGui panel, down the window's left side: the frame's settings (a widget per
// row of cli::frameOptions, with its keys), what the frame costs (a stacked graph of its passes),
// the G-buffer strip, the lights, and the files. Drawn after the tone map, into the window only.
// Widgets are named for input scripts: "--view" (a row), "--view=albedo" (an open combo's item),
// "thumbnail:normal", "light:3", "intensity", and so on (widgets()).
class Panel {
public:
  // The ImGui context and its GLFW and OpenGL 3 backends, its fonts and sizes scaled by the
  // monitor's content scale; `passClock` times the passes it graphs.
  Panel(GLFWwindow* window, Renderer::PassClock passClock);
  ~Panel();
  Panel(const Panel&) = delete;
  Panel& operator=(const Panel&) = delete;

  // Builds the panel and draws it into the bound framebuffer; its widgets change `state` and
  // `scene` as the keys do. `pointer`: an input script's, in place of the mouse.
  void draw(ViewerState& state, Scene& scene, OrbitCamera& camera, const Renderer& renderer,
            const FilesStatus& files, const std::optional<InputScript::Pointer>& pointer);
  // One frame's pass times, with the panel's own (of the frame before), for the cost graph.
  void record(std::vector<Renderer::PassTime> passes);

  const InputScript::Widgets& widgets() const { return widgets_; }
  bool wantsMouse() const;  // the pointer is over the panel, or drags one of its widgets
  bool typing() const;      // a text field has the keyboard
  // Its width in the last frame drawn: a share of the window's (its right edge drags it), within
  // what leaves its widgets room and the frame most of the window.
  float width() const { return width_; }

private:
  void frameSection(ViewerState& state, const Scene& scene, const Renderer& renderer);
  void costSection(const Scene& scene, const Renderer& renderer);
  void gbufferSection(ViewerState& state, const Renderer& renderer);
  void lightsSection(ViewerState& state, Scene& scene, OrbitCamera& camera);
  void timeSection(ViewerState& state, Scene& scene);
  void animationRows(ViewerState& state, Scene& scene);
  void filesSection(ViewerState& state, const FilesStatus& files);
  void remember(const std::string& name);  // the last widget's rectangle
  // keysForOption and keysFor, kept: each scans every key
  const std::string& keys(const std::string& option);
  const std::string& keys(Action action);

  Renderer::PassClock passClock_;
  float scale_ = 1.0f;  // the content scale
  float share_ = 0.0f;  // of the window's width; 0 until the first frame sets the default
  float width_ = 0.0f;
  CostGraph graph_;
  std::map<std::string, std::string> keys_;
  std::map<Action, std::string> actionKeys_;
  InputScript::Widgets widgets_;
  bool countPairs_ = false;  // the Count button, done before the next frame's panel
  std::optional<bench::PixelLightPairs> pairs_;
  std::string pairsOf_;  // the settings they were counted with
};

}  // namespace illum::viewer
