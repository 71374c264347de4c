#include "context/GlfwWindow.hpp"

#include "util/Errors.hpp"

#include <cstdlib>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace illum {

namespace {
GlfwWindow& self(GLFWwindow* w) { return *static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w)); }
}  // namespace

GlfwWindow::GlfwWindow(int width, int height, const std::string& title) {
  if (!glfwInit())
    throw Error("glfw: cannot initialise (is there a display? DISPLAY=" +
                std::string(std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "") + ")");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw Error("glfw: cannot open a " + std::to_string(width) + "x" + std::to_string(height) +
                " OpenGL 4.5 core window");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(0);  // frame times measure the frame, not the display
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
    if (action != GLFW_RELEASE && self(w).callbacks_.key) self(w).callbacks_.key(key, mods);
  });
  glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) {
    if (button == GLFW_MOUSE_BUTTON_LEFT) self(w).dragging_ = action == GLFW_PRESS;
  });
  glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
    GlfwWindow& me = self(w);
    if (me.callbacks_.cursor) me.callbacks_.cursor(x - me.lastX_, y - me.lastY_, me.dragging_);
    me.lastX_ = x, me.lastY_ = y;
  });
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) {
    if (self(w).callbacks_.scroll) self(w).callbacks_.scroll(dy);
  });
  glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
    if (self(w).callbacks_.drop)
      for (int i = 0; i < count; ++i) self(w).callbacks_.drop(paths[i]);
  });
  initialiseGl(reinterpret_cast<void* (*)(const char*)>(&glfwGetProcAddress), "glfw");
}

GlfwWindow::~GlfwWindow() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool GlfwWindow::shouldClose() const { return glfwWindowShouldClose(window_); }
void GlfwWindow::close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void GlfwWindow::pollEvents() { glfwPollEvents(); }
void GlfwWindow::swapBuffers() { glfwSwapBuffers(window_); }
void GlfwWindow::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }
bool GlfwWindow::keyDown(int key) const { return glfwGetKey(window_, key) == GLFW_PRESS; }

std::pair<int, int> GlfwWindow::framebufferSize() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {w, h};
}

}  // namespace illum
