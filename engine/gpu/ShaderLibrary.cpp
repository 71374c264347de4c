#include "gpu/ShaderLibrary.hpp"

#include "gpu/ShaderSources.hpp"
#include "scene/InputFile.hpp"
#include "util/Errors.hpp"

#include <set>
#include <sstream>
#include <stdexcept>

namespace illum {

namespace {

std::optional<std::filesystem::path>& shaderFolder() {
  static std::optional<std::filesystem::path> folder;
  return folder;
}

}  // namespace

void readShadersFrom(std::optional<std::filesystem::path> folder) {
  shaderFolder() = std::move(folder);
}

std::string shaderSource(const std::string& file) {
  if (const auto& folder = shaderFolder())
    return readInputFile(*folder / file, 1 << 20);  // a shader of over 1 MiB is a mistake
  const auto& table = shaderSources();
  const auto it = table.find(file);
  if (it == table.end()) throw Error("no shader file '" + file + "'");
  return std::string(it->second);
}

ShaderFiles readShaderFiles() {
  auto files = std::make_shared<std::map<std::string, std::string>>();
  for (const auto& [file, embedded] : shaderSources()) (*files)[file] = shaderSource(file);
  return files;
}

namespace {

// Appends `file` to `out` with its includes expanded; each file is included once (#pragma once
// semantics).
void expand(const std::map<std::string, std::string>& sources, const std::string& file,
            std::string& out, std::vector<std::string>& files, std::set<std::string>& seen) {
  if (!seen.insert(file).second) return;
  const int index = static_cast<int>(files.size());
  files.push_back(file);
  const auto source = sources.find(file);
  if (source == sources.end()) throw Error("no shader file '" + file + "'");
  std::istringstream in{source->second};
  std::string line;
  int lineNo = 0;
  out += "#line 1 " + std::to_string(index) + "\n";
  while (std::getline(in, line)) {
    ++lineNo;
    const auto pos = line.find("#include");
    const bool directive = pos != std::string::npos && line.find_first_not_of(" \t") == pos;
    if (directive && line.find('<') != std::string::npos) {
      out += "\n";  // a system header of the C++ side of a shared file (inside #ifdef __cplusplus)
    } else if (directive) {
      const auto open = line.find('"'), close = line.rfind('"');
      if (open == std::string::npos || close <= open)
        throw std::runtime_error(file + ":" + std::to_string(lineNo) + ": malformed #include");
      expand(sources, line.substr(open + 1, close - open - 1), out, files, seen);
      out += "#line " + std::to_string(lineNo + 1) + " " + std::to_string(index) + "\n";
    } else {
      out += line + "\n";
    }
  }
}

}  // namespace

gl::ShaderStage ShaderLibrary::preprocess(GLenum type, const std::string& file,
                                          const std::vector<std::string>& defines) const {
  gl::ShaderStage stage{type, "#version 450 core\n" + commonDefines_, {}};
  for (const auto& d : defines) stage.source += "#define " + d + "\n";
  std::set<std::string> seen;
  expand(*files_, file, stage.source, stage.files, seen);
  return stage;
}

const gl::Program& ShaderLibrary::build(const std::vector<std::pair<GLenum, std::string>>& stages,
                                        const std::vector<std::string>& defines) {
  std::string key;
  for (const auto& [type, file] : stages) key += file + "|";
  for (const auto& d : defines) key += d + ";";
  auto& slot = cache_[key];
  if (!slot) {
    std::vector<gl::ShaderStage> built;
    for (const auto& [type, file] : stages) built.push_back(preprocess(type, file, defines));
    slot = std::make_unique<gl::Program>(built);
  }
  return *slot;
}

const gl::Program& ShaderLibrary::compute(const std::string& file,
                                          const std::vector<std::string>& defines) {
  return build({{GL_COMPUTE_SHADER, file}}, defines);
}

const gl::Program& ShaderLibrary::program(const std::string& vertex, const std::string& fragment,
                                          const std::vector<std::string>& defines) {
  return build({{GL_VERTEX_SHADER, vertex}, {GL_FRAGMENT_SHADER, fragment}}, defines);
}

}  // namespace illum
