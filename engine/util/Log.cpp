#include "util/Log.hpp"

#include "util/Printable.hpp"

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
  // Names from files and the command line are data; a message is cut at 16 KiB (a shader's log
  // fits, an echoed multi-megabyte name does not).
  constexpr std::size_t kLongest = 16 << 10;
  std::string text = printable(message.substr(0, kLongest));
  if (message.size() > kLongest) text += "... (" + std::to_string(message.size()) + " bytes)";
  std::fprintf(stderr, "illum: %s%s\n", prefix(level), text.c_str());
}

}  // namespace illum::log
