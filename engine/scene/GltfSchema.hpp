#pragma once
#include <nlohmann/json.hpp>

namespace illum {

// Checks the JSON types of the glTF 2.0 core properties and the KHR_lights_punctual extension that
// illum reads (arrays, objects, indices that fit tinygltf's int, numbers, fixed-length vectors,
// strings, booleans). tinygltf silently skips a property of the wrong type; this turns that into an
// Error naming the property, e.g. "meshes[0].primitives must be an array". Also checks that an
// image's buffer view lies inside its buffer, which tinygltf does not check before decoding the
// image.
void checkGltfSchema(const nlohmann::json& root);

}  // namespace illum
