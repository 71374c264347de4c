#pragma once
#include "gl/Handle.hpp"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <vector>

namespace illum::gl {

struct ShaderStage {
  GLenum type;
  std::string source;               // complete, preprocessed GLSL
  std::vector<std::string> files;   // source-string number -> file name, for error messages
};

// A linked program. Uniforms are set by name (programs here have a handful of them).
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
  void set(const char* name, const glm::mat3& v) const;
  void set(const char* name, const glm::mat4& v) const;

private:
  GLint location(const char* name) const { return glGetUniformLocation(handle_.id(), name); }
  ProgramHandle handle_;
};

}  // namespace illum::gl
