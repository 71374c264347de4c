#pragma once
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace illum::test {

// A bad input made from a valid model (BoxTextured: .gltf, .bin and .png) by one mutation, and the
// fault its error message must name.
struct HostileCase {
  std::string name;
  std::filesystem::path file;
  std::string fault;
};

// BoxTextured copied under the test output folder as NAME/NAME.gltf, with `edit` applied to its
// JSON and `bytes` to its buffer (BoxTextured0.bin: normals at bytes 0-287, positions 288-575,
// texcoords 576-767, 36 uint16 indices 768-839).
std::filesystem::path mutatedBox(const std::string& name,
                                 const std::function<void(nlohmann::json&)>& edit,
                                 const std::function<void(std::string&)>& bytes = {});

// Adds a perspective camera (on its own root node) to a glTF's JSON.
void withCamera(nlohmann::json& gltf, double znear, double zfar);

// Writes every case under the test output folder (once per process) and lists them.
const std::vector<HostileCase>& hostileGltfCases();
std::filesystem::path hostileBase();  // the unmutated copy

}  // namespace illum::test
