#include "gl/Program.hpp"

#include "util/Printable.hpp"

#include <algorithm>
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
  program ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length)
          : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  program ? glGetProgramInfoLog(object, length, nullptr, log.data())
          : glGetShaderInfoLog(object, length, nullptr, log.data());
  return log.c_str();
}

// The names of the plain uniforms a stage declares ("uniform <type> <name>;" or "[n];"), blocks
// excluded. Declarations inside #if blocks of other variants count too: declared, only inactive
// here.
void declaredUniforms(const std::string& source, std::vector<std::pair<std::string, GLint>>& out) {
  static const std::regex declaration(
      R"(\buniform\s+(?:(?:lowp|mediump|highp)\s+)?\w+\s+(\w+)\s*[;\[])");
  for (auto it = std::sregex_iterator(source.begin(), source.end(), declaration);
       it != std::sregex_iterator(); ++it)
    out.emplace_back((*it)[1].str(), -1);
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
      throw std::runtime_error("shader compilation failed: " + oneLine(log));
    }
    glAttachShader(handle_.id(), shader);
    shaders.push_back(shader);
    declaredUniforms(stage.source, uniforms_);
    if (!stage.files.empty()) files_ += (files_.empty() ? "" : " + ") + stage.files.front();
  }
  glLinkProgram(handle_.id());
  for (GLuint s : shaders) glDeleteShader(s);
  GLint ok = GL_FALSE;
  glGetProgramiv(handle_.id(), GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("shader link failed:\n" + infoLog(handle_.id(), true));
  std::sort(uniforms_.begin(), uniforms_.end());
  uniforms_.erase(std::unique(uniforms_.begin(), uniforms_.end()), uniforms_.end());
  for (auto& [name, location] : uniforms_)
    location = glGetUniformLocation(handle_.id(), name.c_str());
}

GLint Program::location(const char* name) const {
  for (const auto& [declared, location] : uniforms_)
    if (declared == name) return location;
  throw std::logic_error("the program " + files_ + " declares no uniform '" + name + "'");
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
void Program::set(const char* name, const glm::ivec4& v) const {
  glProgramUniform4iv(id(), location(name), 1, glm::value_ptr(v));
}
void Program::set(const char* name, const glm::mat3& v) const {
  glProgramUniformMatrix3fv(id(), location(name), 1, GL_FALSE, glm::value_ptr(v));
}
void Program::set(const char* name, std::span<const glm::mat3> v) const {
  glProgramUniformMatrix3fv(id(), location(name), static_cast<GLsizei>(v.size()), GL_FALSE,
                            glm::value_ptr(v.front()));
}
void Program::set(const char* name, std::span<const glm::vec4> v) const {
  glProgramUniform4fv(id(), location(name), static_cast<GLsizei>(v.size()),
                      glm::value_ptr(v.front()));
}
void Program::set(const char* name, const glm::mat4& v) const {
  glProgramUniformMatrix4fv(id(), location(name), 1, GL_FALSE, glm::value_ptr(v));
}

}  // namespace illum::gl
