#pragma once
#include "gl/Handle.hpp"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace illum::gl {

struct ShaderStage {
  GLenum type;
  std::string source;              // complete, preprocessed GLSL
  std::vector<std::string> files;  // source-string number -> file name, for error messages
};

// A linked program. Uniforms are set by name (programs here have a handful of them). Setting a name
// the program's sources never declare is a bug (a typo, a stale pass) and throws; a declared
// uniform the compiler optimised away (an unused branch of this variant) is set silently, as GL
// does.
class Program {
public:
  Program() = default;
  explicit Program(const std::vector<ShaderStage>& stages);

  void use() const { glUseProgram(handle_.id()); }
  GLuint id() const { return handle_.id(); }

  void set(const char* name, int v) const;
  void set(const char* name, float v) const;
  void set(const char* name, const glm::vec2& v) const;
  void set(const char* name, const glm::vec3& v) const;
  void set(const char* name, const glm::vec4& v) const;
  void set(const char* name, const glm::ivec4& v) const;
  void set(const char* name, const glm::mat3& v) const;
  void set(const char* name, std::span<const glm::mat3> v) const;  // a uniform array
  void set(const char* name, std::span<const glm::vec4> v) const;  // a uniform array
  void set(const char* name, const glm::mat4& v) const;

private:
  // -1 for a declared but inactive uniform; throws if undeclared
  GLint location(const char* name) const;
  ProgramHandle handle_;
  std::vector<std::pair<std::string, GLint>> uniforms_;  // every uniform the sources declare
  std::string files_;                                    // the stages' files, for the error
};

}  // namespace illum::gl
