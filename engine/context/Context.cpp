#include "context/Context.hpp"

#include "gl/Debug.hpp"
#include "gl/Gl.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"

namespace illum {

std::unique_ptr<Context> Context::create(Backend backend) {
  return backend == Backend::EGL ? createEglContext() : createOsmesaContext();
}

Context::Backend Context::parseBackend(std::string_view name) {
  if (name == "osmesa") return Backend::OSMesa;
  if (name == "egl") return Backend::EGL;
  throw UsageError("--context must be osmesa or egl, not '" + std::string(name) + "'");
}

std::string Context::renderer() const {
  const auto* text = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return text ? text : "unknown";
}

void initialiseGl(void* (*getProcAddress)(const char*), std::string_view backendName) {
  const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(getProcAddress));
  if (version == 0) throw Error(std::string(backendName) + ": could not load OpenGL entry points");
  if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 45)
    throw Error(std::string(backendName) + ": OpenGL 4.5 core is required, the context offers " +
                std::to_string(GLAD_VERSION_MAJOR(version)) + "." +
                std::to_string(GLAD_VERSION_MINOR(version)));
  gl::installDebugOutput();
  log::debug("{}: {} / {}", backendName, reinterpret_cast<const char*>(glGetString(GL_RENDERER)),
             reinterpret_cast<const char*>(glGetString(GL_VERSION)));
}

}  // namespace illum
