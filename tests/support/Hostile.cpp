#include "support/Hostile.hpp"

#include "support/Models.hpp"

#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>

namespace illum::test {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path kDir = fs::path(ILLUM_TEST_OUTPUT) / "hostile";

std::string readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void writeAll(const fs::path& file, const std::string& bytes) { std::ofstream(file, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size())); }

void fill(std::string& buffer, std::size_t offset, std::size_t length, const void* value, std::size_t size) {
  for (std::size_t at = offset; at + size <= offset + length; at += size) std::memcpy(buffer.data() + at, value, size);
}

constexpr std::size_t kPositions = 288;  // BoxTextured0.bin: 24 x vec3 normals, then 24 x vec3 positions

}  // namespace

fs::path mutatedBox(const std::string& name, const std::function<void(json&)>& edit, const std::function<void(std::string&)>& bytes) {
  const fs::path source = asset("gltf/BoxTextured/glTF");
  const fs::path dir = kDir / name;
  fs::create_directories(dir);
  json gltf = json::parse(readAll(source / "BoxTextured.gltf"));
  if (edit) edit(gltf);
  std::string buffer = readAll(source / "BoxTextured0.bin");
  if (bytes) bytes(buffer);
  writeAll(dir / "BoxTextured0.bin", buffer);
  fs::copy_file(source / "CesiumLogoFlat.png", dir / "CesiumLogoFlat.png", fs::copy_options::overwrite_existing);
  const fs::path file = dir / (name + ".gltf");
  writeAll(file, gltf.dump(1));
  return file;
}

namespace {

HostileCase make(const std::string& name, const std::string& fault, const std::function<void(json&)>& edit,
                 const std::function<void(std::string&)>& bytes = {}) {
  return {name, mutatedBox(name, edit, bytes), fault};
}

HostileCase raw(const std::string& name, const std::string& extension, const std::string& contents, const std::string& fault) {
  fs::create_directories(kDir / name);
  const fs::path file = kDir / name / (name + extension);
  writeAll(file, contents);
  return {name, file, fault};
}

}  // namespace

fs::path hostileBase() { return mutatedBox("original", {}); }

const std::vector<HostileCase>& hostileGltfCases() {
  static const std::vector<HostileCase> cases = [] {
    const std::string gltf = readAll(asset("gltf/BoxTextured/glTF/BoxTextured.gltf"));
    const std::string glb = readAll(asset("gltf/Box/glTF-Binary/Box.glb"));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const std::uint16_t far = 60000;
    return std::vector<HostileCase>{
        raw("empty", ".gltf", "", "the file is empty"),
        raw("truncated-json", ".gltf", gltf.substr(0, gltf.size() / 2), "parse error"),
        raw("truncated-glb", ".glb", glb.substr(0, glb.size() * 3 / 5), "Invalid glTF binary"),
        raw("not-json", ".gltf", std::string("\x89PNG\r\n\x1a\n\0\0garbage", 18), "parse error"),
        make("short-buffer", "buffer", {}, [](std::string& b) { b.resize(400); }),
        make("missing-buffer", "nowhere.bin", [](json& j) { j["buffers"][0]["uri"] = "nowhere.bin"; }),
        make("garbage-data-uri", "Failed to decode", [](json& j) { j["buffers"][0]["uri"] = "data:application/octet-stream;base64,!!!"; }),
        make("missing-image", "no usable image", [](json& j) { j["images"][0]["uri"] = "nowhere.png"; }),
        make("accessor-past-its-view", "do not fit in bufferView", [](json& j) { j["accessors"][1]["count"] = 1000; }),
        make("huge-count", "more would pass the limit of 16777216", [](json& j) { j["accessors"][0]["count"] = 4294967295u; }),
        make("negative-count", "accessors[0].count", [](json& j) { j["accessors"][0]["count"] = -1; }),
        make("view-past-its-buffer", "bufferView", [](json& j) { j["bufferViews"][0]["byteOffset"] = 1000000000; }),
        make("float-indices", "indices", [](json& j) { j["accessors"][0]["componentType"] = 5126; }),
        make("indices-out-of-range", "out-of-range indices", {}, [&](std::string& b) { fill(b, 768, 72, &far, sizeof far); }),
        make("nan-positions", "non-finite positions", {}, [&](std::string& b) { fill(b, kPositions, 288, &nan, sizeof nan); }),
        make("bad-mesh-index", "mesh", [](json& j) { j["nodes"][1]["mesh"] = 7; }),
    };
  }();
  return cases;
}

}  // namespace illum::test
