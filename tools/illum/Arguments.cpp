#include "Arguments.hpp"

#include "util/Errors.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <charconv>
#include <cmath>

namespace illum::cli {

namespace {

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

}  // namespace

float parseNumber(const std::string& text, const std::string& option, double min, double max) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v) || v < min || v > max)
    throw UsageError(
        fmt::format("{} expects a number in [{}, {}], got {}", option, min, max, excerpt(text)));
  return static_cast<float>(v);
}

int parseWhole(const std::string& text, const std::string& option, long long min, long long max) {
  long long v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || v < min || v > max)
    throw UsageError(fmt::format("{} expects a whole number in [{}, {}], got {}", option, min, max,
                                 excerpt(text)));
  return static_cast<int>(v);
}

std::pair<int, int> parseSize(const std::string& text, const std::string& option) {
  const auto x = text.find('x');
  if (x == std::string::npos) throw UsageError(option + " expects WxH, got " + excerpt(text));
  // The context's own largest texture is checked once it exists.
  return {parseWhole(text.substr(0, x), option + " width", 1, 65536),
          parseWhole(text.substr(x + 1), option + " height", 1, 65536)};
}

Arguments::Arguments(const std::vector<std::string>& args, const std::vector<std::string>& valued,
                     const std::vector<std::string>& flags) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() < 2 || a[0] != '-') {
      positional_.push_back(a);
    } else if (contains(valued, a)) {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      if (values_.count(a)) throw UsageError(a + " is given twice");
      values_[a] = args[++i];
    } else if (contains(flags, a)) {
      flags_[a] = true;
    } else {
      throw UsageError("unknown option " + excerpt(a));
    }
  }
}

std::optional<std::string> Arguments::value(const std::string& name) const {
  const auto it = values_.find(name);
  return it == values_.end() ? std::nullopt : std::optional(it->second);
}

std::optional<float> Arguments::number(const std::string& name, double min, double max) const {
  const auto v = value(name);
  return v ? std::optional(parseNumber(*v, name, min, max)) : std::nullopt;
}

std::optional<int> Arguments::whole(const std::string& name, long long min, long long max) const {
  const auto v = value(name);
  return v ? std::optional(parseWhole(*v, name, min, max)) : std::nullopt;
}

std::optional<glm::vec3> Arguments::triple(const std::string& name, double min, double max) const {
  const auto v = value(name);
  if (!v) return std::nullopt;
  const auto a = v->find(','), b = v->find(',', a == std::string::npos ? a : a + 1);
  if (a == std::string::npos || b == std::string::npos || v->find(',', b + 1) != std::string::npos)
    throw UsageError(name + " expects R,G,B, got " + excerpt(*v));
  return glm::vec3(parseNumber(v->substr(0, a), name, min, max),
                   parseNumber(v->substr(a + 1, b - a - 1), name, min, max),
                   parseNumber(v->substr(b + 1), name, min, max));
}

std::optional<std::pair<int, int>> Arguments::size(const std::string& name) const {
  const auto v = value(name);
  return v ? std::optional(parseSize(*v, name)) : std::nullopt;
}

}  // namespace illum::cli
