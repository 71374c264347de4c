#pragma once
#include <glm/vec3.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace illum::cli {

// The strict parsers behind every numeric option: the whole text must be the number ("16abc", "1.9"
// for a whole number and "1e9" past the range are refused), and each option states its range, so an
// absurd value is a usage error naming the option instead of a black image or a run that never
// ends.
float parseNumber(const std::string& text, const std::string& option, double min, double max);
int parseWhole(const std::string& text, const std::string& option, long long min, long long max);
std::pair<int, int> parseSize(const std::string& text,
                              const std::string& option);  // WxH, each 1..65536

// `--name value` options and positional arguments, checked against the options a command accepts.
class Arguments {
public:
  // `valued`: options that take a value; `flags`: options that do not. Unknown ones throw
  // UsageError.
  Arguments(const std::vector<std::string>& args, const std::vector<std::string>& valued,
            const std::vector<std::string>& flags);

  const std::vector<std::string>& positional() const { return positional_; }
  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  std::optional<std::string> value(const std::string& name) const;

  std::optional<float> number(const std::string& name, double min, double max) const;
  std::optional<int> whole(const std::string& name, long long min, long long max) const;
  std::optional<glm::vec3> triple(const std::string& name, double min, double max) const;  // R,G,B
  std::optional<std::pair<int, int>> size(const std::string& name) const;                  // WxH

private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
  std::map<std::string, bool> flags_;
};

}  // namespace illum::cli
