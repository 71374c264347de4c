#pragma once
#include "context/Context.hpp"

#include <functional>
#include <string>

struct GLFWwindow;

namespace illum {

// The window backend: a GLFW window with an OpenGL 4.5 core context, events delivered to callbacks.
// Needs an X server (Xvfb in tests).
class GlfwWindow final : public Context {
public:
  struct Callbacks {
    std::function<void(int key, int mods)> key;  // press and repeat
    std::function<void(double dx, double dy, bool dragging)> cursor;
    std::function<void(double dy)> scroll;
    std::function<void(const std::string& path)> drop;  // a file dropped onto the window
  };

  GlfwWindow(int width, int height, const std::string& title);
  ~GlfwWindow() override;
  Backend backend() const override { return Backend::GLFW; }

  void setCallbacks(Callbacks callbacks) { callbacks_ = std::move(callbacks); }
  bool shouldClose() const;
  void close();
  void pollEvents();
  void swapBuffers();
  void setTitle(const std::string& title);
  std::pair<int, int> framebufferSize() const;
  bool keyDown(int key) const;
  GLFWwindow* handle() const { return window_; }  // for the viewer's Dear ImGui backend

private:
  GLFWwindow* window_ = nullptr;
  Callbacks callbacks_;
  double lastX_ = 0.0, lastY_ = 0.0;
  bool dragging_ = false;
};

}  // namespace illum
