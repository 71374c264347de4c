#include "Arguments.hpp"

#include "util/Errors.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace illum::cli {

namespace {

float parseFloat(const std::string& text, const std::string& option) {
  float v = 0.0f;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v))
    throw UsageError(option + " expects a finite number, got '" + text + "'");
  return v;
}

int parseInt(const std::string& text, const std::string& option) {
  int v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end) throw UsageError(option + " expects WxH with whole numbers, got '" + text + "'");
  return v;
}

bool contains(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

}  // namespace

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
      throw UsageError("unknown option '" + a + "'");
    }
  }
}

std::optional<std::string> Arguments::value(const std::string& name) const {
  const auto it = values_.find(name);
  return it == values_.end() ? std::nullopt : std::optional(it->second);
}

std::optional<float> Arguments::number(const std::string& name) const {
  const auto v = value(name);
  return v ? std::optional(parseFloat(*v, name)) : std::nullopt;
}

std::optional<glm::vec3> Arguments::triple(const std::string& name) const {
  const auto v = value(name);
  if (!v) return std::nullopt;
  const auto a = v->find(','), b = v->find(',', a == std::string::npos ? a : a + 1);
  if (a == std::string::npos || b == std::string::npos || v->find(',', b + 1) != std::string::npos)
    throw UsageError(name + " expects R,G,B, got '" + *v + "'");
  return glm::vec3(parseFloat(v->substr(0, a), name), parseFloat(v->substr(a + 1, b - a - 1), name),
                   parseFloat(v->substr(b + 1), name));
}

std::optional<std::pair<int, int>> Arguments::size(const std::string& name) const {
  const auto v = value(name);
  if (!v) return std::nullopt;
  const auto x = v->find('x');
  if (x == std::string::npos) throw UsageError(name + " expects WxH, got '" + *v + "'");
  return std::pair(parseInt(v->substr(0, x), name), parseInt(v->substr(x + 1), name));
}

}  // namespace illum::cli
