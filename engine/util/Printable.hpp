#pragma once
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

// `text` quoted for a message, cut after `keep` bytes with its full size: a 20 MB key from a file
// is named, not echoed.
inline std::string excerpt(std::string_view text, std::size_t keep = 80) {
  if (text.size() <= keep) return "'" + printable(text) + "'";
  return "'" + printable(text.substr(0, keep)) + "...' (" + std::to_string(text.size()) + " bytes)";
}

}  // namespace illum
