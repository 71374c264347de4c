#pragma once
// Minimal leveled logging to stderr; --verbose raises the level to debug.
#include <fmt/format.h>
#include <string_view>

namespace illum::log {

enum class Level { Debug, Info, Warn, Error };
void setLevel(Level);
void write(Level, std::string_view message);

template <class... A>
void debug(fmt::format_string<A...> f, A&&... a) {
  write(Level::Debug, fmt::format(f, std::forward<A>(a)...));
}
template <class... A>
void info(fmt::format_string<A...> f, A&&... a) {
  write(Level::Info, fmt::format(f, std::forward<A>(a)...));
}
template <class... A>
void warn(fmt::format_string<A...> f, A&&... a) {
  write(Level::Warn, fmt::format(f, std::forward<A>(a)...));
}
template <class... A>
void error(fmt::format_string<A...> f, A&&... a) {
  write(Level::Error, fmt::format(f, std::forward<A>(a)...));
}

}  // namespace illum::log
