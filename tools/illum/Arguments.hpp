#pragma once
#include <glm/vec3.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace illum::cli {

// `--name value` options and positional arguments, checked against the options a command accepts.
class Arguments {
public:
  // `valued`: options that take a value; `flags`: options that do not. Unknown ones throw UsageError.
  Arguments(const std::vector<std::string>& args, const std::vector<std::string>& valued,
            const std::vector<std::string>& flags);

  const std::vector<std::string>& positional() const { return positional_; }
  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  std::optional<std::string> value(const std::string& name) const;

  std::optional<float> number(const std::string& name) const;
  std::optional<glm::vec3> triple(const std::string& name) const;           // R,G,B
  std::optional<std::pair<int, int>> size(const std::string& name) const;  // WxH

private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
  std::map<std::string, bool> flags_;
};

}  // namespace illum::cli
