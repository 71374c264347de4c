#pragma once
#include <filesystem>
#include <string>

namespace tinygltf {
class TinyGLTF;
}

namespace illum {

// tinygltf's own file callbacks expand paths with wordexp() and read a directory as a file of size
// 2^63 (a URI that decodes to ""): these read only regular files, of a sane size, at the path given.
void useSafeFileCallbacks(tinygltf::TinyGLTF& loader);

// The JSON text of a .gltf, or the JSON chunk of a .glb; empty when the container is malformed (tinygltf
// then reports what is wrong with it).
std::string gltfJson(const std::filesystem::path& file, bool binary);

}  // namespace illum
