#pragma once
#include <fmt/format.h>
#include <cmath>
#include <string>
#include <string_view>

namespace illum {

// `text` with control characters (a NUL, an escape sequence, a newline) written as \xNN: names from
// a file or the command line reach the terminal as data, and a NUL cannot cut a message short.
inline std::string printable(std::string_view text) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f)
      out += std::string("\\x") + hex[u >> 4] + hex[u & 15];
    else
      out += c;
  }
  return out;
}

// Messages of several lines (tinygltf's, a shader compile log) as one line, joined by "; ": the
// log escapes a newline, as it does in a name from a file.
inline std::string oneLine(std::string text) {
  text.erase(text.find_last_not_of('\n') + 1);
  for (auto at = text.find('\n'); at != std::string::npos; at = text.find('\n', at))
    text.replace(at, 1, "; ");
  return text;
}

// A range's bounds as a message shows them: a float's bound without its double digits (0.4, not
// 0.4000000059604645).
inline std::string rangeOf(double min, double max) {
  const auto bound = [](double v) {
    return v == std::floor(v) && std::abs(v) < 1e15 ? fmt::format("{:.0f}", v)
                                                    : fmt::format("{:.7g}", v);
  };
  return "[" + bound(min) + ", " + bound(max) + "]";
}

// `text` quoted for a message, cut after `keep` bytes with its full size: a 20 MB key from a file
// is named, not echoed.
inline std::string excerpt(std::string_view text, std::size_t keep = 80) {
  if (text.size() <= keep) return "'" + printable(text) + "'";
  return "'" + printable(text.substr(0, keep)) + "...' (" + std::to_string(text.size()) + " bytes)";
}

}  // namespace illum
