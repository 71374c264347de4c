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

// Levenshtein distance: how many letters to insert, delete or change to turn a into b.
std::size_t distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// The known option nearest a misspelt one, within two letters ("--sise": "--size").
std::string suggestion(const std::string& option, const std::vector<std::string>& valued,
                       const std::vector<std::string>& flags) {
  if (option.size() > 64) return "";
  std::string best;
  std::size_t bestDistance = 3;
  for (const auto* known : {&valued, &flags})
    for (const auto& k : *known)
      if (const std::size_t d = distance(option, k); d < bestDistance) {
        best = k;
        bestDistance = d;
      }
  return best.empty() ? "" : " (did you mean " + best + "?)";
}

}  // namespace

float parseNumber(const std::string& text, const std::string& option, double min, double max) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v) || v < min || v > max)
    throw UsageError(
        fmt::format("{} expects a number in {}, got {}", option, rangeOf(min, max), excerpt(text)));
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
      throw UsageError("unknown option " + excerpt(a) + suggestion(a, valued, flags));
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
