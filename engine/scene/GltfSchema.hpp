#pragma once
#include <string>

namespace illum {

// Checks the JSON types of the glTF 2.0 core properties illum reads (arrays, objects, indices, numbers,
// strings, booleans). tinygltf silently skips a property of the wrong type; this turns that into an Error
// naming the property, e.g. "meshes[0].primitives must be an array". Also checks that an image's buffer
// view lies inside its buffer, which tinygltf does not check before decoding the image.
void checkGltfSchema(const std::string& json);

}  // namespace illum
