#pragma once
#include <memory>
#include <string>
#include <string_view>

namespace illum {

// An OpenGL 4.5 core context made current on this thread, with the glad loader initialised.
// Headless backends (OSMesa, EGL) render into the engine's own framebuffers; the window backend
// (GlfwWindow) adds a window to present them in.
class Context {
public:
  enum class Backend { OSMesa, EGL, GLFW };

  virtual ~Context() = default;
  virtual Backend backend() const = 0;
  std::string renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

  static std::unique_ptr<Context> create(Backend backend);
  static Backend parseBackend(std::string_view name);  // "osmesa" | "egl"; throws UsageError
};

std::unique_ptr<Context> createOsmesaContext();
std::unique_ptr<Context> createEglContext();

// Loads GL through `getProcAddress`, checks for 4.5 and hooks up KHR_debug (shared by all
// backends).
void initialiseGl(void* (*getProcAddress)(const char*), std::string_view backendName);

}  // namespace illum
