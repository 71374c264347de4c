#include "gl/Program.hpp"

#include <glm/gtc/type_ptr.hpp>
#include <regex>
#include <stdexcept>

namespace illum::gl {

namespace {

// Mesa reports "0:12(5): error": rewrite the source-string number into the file name it stands for.
std::string nameFiles(const std::string& log, const std::vector<std::string>& files) {
  static const std::regex where(R"((\d+):(\d+)\((\d+)\))");
  std::string out;
  auto begin = std::sregex_iterator(log.begin(), log.end(), where);
  std::size_t last = 0;
  for (auto it = begin; it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    const std::size_t index = std::stoul(m[1]);
    out += log.substr(last, m.position() - last);
    out += (index < files.size() ? files[index] : m[1].str()) + ":" + m[2].str();
    last = m.position() + m.length();
  }
  return out + log.substr(last);
}

std::string infoLog(GLuint object, bool program) {
  GLint length = 0;
  program ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length) : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  program ? glGetProgramInfoLog(object, length, nullptr, log.data())
          : glGetShaderInfoLog(object, length, nullptr, log.data());
  return log.c_str();
}

}  // namespace

Program::Program(const std::vector<ShaderStage>& stages) {
  handle_ = ProgramHandle(glCreateProgram());
  std::vector<GLuint> shaders;
  for (const auto& stage : stages) {
    const GLuint shader = glCreateShader(stage.type);
    const char* text = stage.source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      const std::string log = nameFiles(infoLog(shader, false), stage.files);
      glDeleteShader(shader);
      for (GLuint s : shaders) glDeleteShader(s);
      throw std::runtime_error("shader compilation failed:\n" + log);
    }
    glAttachShader(handle_.id(), shader);
    shaders.push_back(shader);
  }
  glLinkProgram(handle_.id());
  for (GLuint s : shaders) glDeleteShader(s);
  GLint ok = GL_FALSE;
  glGetProgramiv(handle_.id(), GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("shader link failed:\n" + infoLog(handle_.id(), true));
}

void Program::set(const char* name, int v) const { glProgramUniform1i(id(), location(name), v); }
void Program::set(const char* name, float v) const { glProgramUniform1f(id(), location(name), v); }
void Program::set(const char* name, const glm::vec2& v) const {
  glProgramUniform2fv(id(), location(name), 1, glm::value_ptr(v));
}
void Program::set(const char* name, const glm::vec3& v) const {
  glProgramUniform3fv(id(), location(name), 1, glm::value_ptr(v));
}
void Program::set(const char* name, const glm::vec4& v) const {
  glProgramUniform4fv(id(), location(name), 1, glm::value_ptr(v));
}
void Program::set(const char* name, const glm::mat3& v) const {
  glProgramUniformMatrix3fv(id(), location(name), 1, GL_FALSE, glm::value_ptr(v));
}
void Program::set(const char* name, const glm::mat4& v) const {
  glProgramUniformMatrix4fv(id(), location(name), 1, GL_FALSE, glm::value_ptr(v));
}

}  // namespace illum::gl
