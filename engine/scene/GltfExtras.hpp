#pragma once
#include <glm/vec3.hpp>
#include <optional>
#include <string>

namespace tinygltf {
class Value;
}

namespace illum {

// Typed access to the `extras.illum` object of a glTF element; a wrong type throws Error naming
// `where`.
class IllumExtras {
public:
  IllumExtras(const tinygltf::Value& extras, std::string where);

  std::optional<double> number(const char* key) const;
  std::optional<glm::vec3> color(const char* key) const;
  std::optional<std::string> string(const char* key) const;
  std::optional<bool> boolean(const char* key) const;

private:
  const tinygltf::Value* illum_ = nullptr;
  std::string where_;
};

}  // namespace illum
