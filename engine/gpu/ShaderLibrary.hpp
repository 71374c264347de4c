#pragma once
#include "gl/Program.hpp"
#include "gpu/ShaderSources.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace illum {

// Builds programs from the shader files: resolves #include "..." (emitting #line so errors name the
// right file), prepends variant #defines, and caches each (files, defines) program once, from the
// files it is given (readShaderFiles).
class ShaderLibrary {
public:
  explicit ShaderLibrary(std::string commonDefines, ShaderFiles files = readShaderFiles())
      : commonDefines_(std::move(commonDefines)), files_(std::move(files)) {}

  const gl::Program& program(const std::string& vertex, const std::string& fragment,
                             const std::vector<std::string>& defines = {});
  const gl::Program& compute(const std::string& file, const std::vector<std::string>& defines = {});

  // The preprocessed text of one stage (exposed for tests of the preprocessor).
  gl::ShaderStage preprocess(GLenum type, const std::string& file,
                             const std::vector<std::string>& defines) const;

private:
  const gl::Program& build(const std::vector<std::pair<GLenum, std::string>>& stages,
                           const std::vector<std::string>& defines);
  std::string commonDefines_;
  ShaderFiles files_;
  std::map<std::string, std::unique_ptr<gl::Program>> cache_;
};

}  // namespace illum
