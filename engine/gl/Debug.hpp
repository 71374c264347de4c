#pragma once
#include <string>

namespace illum::gl {

// Routes KHR_debug messages to the log and counts errors, so tests can fail on any GL error.
void installDebugOutput();
int errorCount();
void resetErrorCount();
std::string lastError();

// A named region in GL debuggers and in the KHR_debug log (RAII push/pop).
class DebugGroup {
public:
  explicit DebugGroup(const char* name);
  ~DebugGroup();
  DebugGroup(const DebugGroup&) = delete;
  DebugGroup& operator=(const DebugGroup&) = delete;
};

}  // namespace illum::gl
