#include "util/Log.hpp"

#include <atomic>
#include <cstdio>

namespace illum::log {

namespace {
std::atomic<Level> g_level{Level::Info};
const char* prefix(Level level) {
  switch (level) {
    case Level::Debug: return "debug: ";
    case Level::Info: return "";
    case Level::Warn: return "warning: ";
    case Level::Error: return "error: ";
  }
  return "";
}
}  // namespace

void setLevel(Level level) { g_level = level; }

void write(Level level, std::string_view message) {
  if (level < g_level.load()) return;
  std::fprintf(stderr, "illum: %s%.*s\n", prefix(level), static_cast<int>(message.size()), message.data());
}

}  // namespace illum::log
