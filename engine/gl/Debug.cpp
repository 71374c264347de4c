#include "gl/Debug.hpp"

#include "gl/Gl.hpp"
#include "util/Log.hpp"

#include <atomic>
#include <mutex>

namespace illum::gl {

namespace {
std::atomic<int> g_errors{0};
std::mutex g_lastMutex;
std::string g_last;

void GLAD_API_PTR onMessage(GLenum, GLenum type, GLuint, GLenum severity, GLsizei,
                            const GLchar* message, const void*) {
  if (type == GL_DEBUG_TYPE_PUSH_GROUP || type == GL_DEBUG_TYPE_POP_GROUP) return;
  if (type == GL_DEBUG_TYPE_ERROR) {
    ++g_errors;
    std::lock_guard lock(g_lastMutex);
    g_last = message;
    log::error("GL: {}", message);
  } else if (severity != GL_DEBUG_SEVERITY_NOTIFICATION) {
    log::debug("GL: {}", message);
  }
}
}  // namespace

void installDebugOutput() {
  // OSMesa gives no debug-context flag, but the callback still fires once output is enabled.
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(onMessage, nullptr);
}

int errorCount() { return g_errors.load(); }
void resetErrorCount() { g_errors = 0; }
std::string lastError() {
  std::lock_guard lock(g_lastMutex);
  return g_last;
}

DebugGroup::DebugGroup(const char* name) {
  glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, -1, name);
}
DebugGroup::~DebugGroup() { glPopDebugGroup(); }

}  // namespace illum::gl
