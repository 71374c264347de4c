// libFuzzer target for the text a user types: scene files (every key, the objects they place, the
// light generators, the sun) and the command line's numeric parsing. The first line of an input is
// parsed as one option value by each of the CLI's parsers; the rest is a .scene.json in a folder
// that also holds triangle.gltf, so "gltf" objects load a real model. An illum::Error (UsageError
// included) is the expected answer to bad input; a crash, a sanitizer report, another exception or
// a timeout is a finding.
#include "Arguments.hpp"
#include "scene/SceneFile.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"

#include <unistd.h>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string_view>

namespace {

// One triangle, its buffer inline.
constexpr const char* kTriangle =
    R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}],
  "bufferViews": [{"buffer": 0, "byteLength": 36}],
  "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})";

const std::filesystem::path& folder() {
  static const std::filesystem::path dir = [] {
    auto d =
        std::filesystem::temp_directory_path() / ("illum-fuzz-scene-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    std::ofstream(d / "triangle.gltf") << kTriangle;
    return d;
  }();
  return dir;
}

template <class F>
void expectingErrors(F f) {
  try {
    f();
  } catch (const illum::Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  illum::log::setLevel(illum::log::Level::Error);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace illum::cli;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const auto newline = bytes.find('\n');
  const std::string value(bytes.substr(0, newline));
  expectingErrors([&] { parseNumber(value, "--time", -1e9, 1e9); });
  expectingErrors([&] { parseWhole(value, "--frames", 1, 100000); });
  expectingErrors([&] { parseSize(value, "--size"); });
  expectingErrors([&] {
    Arguments({"--ambient", value}, {"--ambient"}, {}).triple("--ambient", 0.0, 1e3);
  });
  expectingErrors([&] { Arguments({value, "--x", value}, {"--x"}, {"--y"}); });
  if (newline == std::string_view::npos) return 0;
  const auto file = folder() / "input.scene.json";
  const auto text = bytes.substr(newline + 1);
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(text.data(), static_cast<std::streamsize>(text.size()));
  expectingErrors([&] {
    illum::Scene scene = illum::loadScene(file);
    illum::regenerateLights(scene, 4.0f);  // the viewer's L key, twice
  });
  std::filesystem::remove(file);
  return 0;
}
