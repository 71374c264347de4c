#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace illum {

// Bounds-checked reading of glTF accessors: every offset, stride and count is checked against the
// buffer before a byte is read, and a bad one throws Error naming the accessor.
// Floats come back as `components` floats per element (normalized integers converted per the spec).
std::vector<float> readFloats(const tinygltf::Model& model, int accessor, int components);
std::vector<std::uint32_t> readIndices(const tinygltf::Model& model, int accessor);

}  // namespace illum
