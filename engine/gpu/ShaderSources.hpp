#pragma once
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace illum {

// Every file under shaders/, by path relative to it; generated at build time
// (cmake/EmbedShaders.cmake).
const std::map<std::string, std::string_view>& shaderSources();

// Where shader files are read from for programs built from now on: the embedded copies (nullopt,
// the default), or a folder of the same files on disk (the viewer's reload of edited shaders).
void readShadersFrom(std::optional<std::filesystem::path> folder);
std::string shaderSource(const std::string& file);  // throws Error naming a file that is missing

// Every shader file (by path under shaders/), read now from where readShadersFrom says: what a
// renderer builds all its programs from, whatever happens on disk later.
using ShaderFiles = std::shared_ptr<const std::map<std::string, std::string>>;
ShaderFiles readShaderFiles();

}  // namespace illum
