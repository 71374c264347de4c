// libFuzzer target for everything that reads a scene from bytes: glTF (.gltf JSON and .glb) through
// tinygltf and illum's own checks, and illum scene files. The bytes are written to a file whose
// extension follows their content (GLB magic, a glTF "asset", else a scene file), so each input
// runs the same path as `illum render FILE`. An illum::Error is the expected answer to bad input;
// anything else (a crash, a sanitizer report, another exception, a timeout) is a finding.
// tools/fuzz.sh runs it.
#include "scene/SceneFile.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"

#include <unistd.h>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string_view>

namespace {

std::filesystem::path scratch(const char* extension) {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("illum-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir / (std::string("input") + extension);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  illum::log::setLevel(illum::log::Level::Error);  // warnings about skipped primitives would flood
                                                   // the fuzzer's output
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const char* extension = bytes.starts_with("glTF")                           ? ".glb"
                          : bytes.find("\"asset\"") != std::string_view::npos ? ".gltf"
                                                                              : ".scene.json";
  const auto file = scratch(extension);
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(size));
  try {
    illum::loadScene(file);
  } catch (const illum::Error&) {
  }
  std::filesystem::remove(file);
  return 0;
}
