#include "scene/GltfFiles.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <tiny_gltf.h>

namespace illum {

namespace {

constexpr std::uintmax_t kLargestFile = std::uintmax_t{1} << 31;

bool fileExists(const std::string& path, void*) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

std::string expandPath(const std::string& path, void*) { return path; }

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    if (err) *err += "File not found : " + path + "\n";
    return false;
  }
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > kLargestFile) {
    if (err) *err += "File too large or unreadable : " + path + "\n";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  out->resize(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size));
  if (!in) {
    if (err) *err += "Could not read : " + path + "\n";
    return false;
  }
  return true;
}

bool refuseWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "illum never writes through the glTF loader\n";
  return false;
}

}  // namespace

void useSafeFileCallbacks(tinygltf::TinyGLTF& loader) {
  loader.SetFsCallbacks({&fileExists, &expandPath, &readWholeFile, &refuseWrite, nullptr});
}

std::string gltfJson(const std::filesystem::path& file, bool binary) {
  std::ifstream in(file, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!binary) return bytes;
  // GLB: 12-byte header, then chunk 0 = {uint32 length, uint32 type 'JSON', data}.
  if (bytes.size() < 20) return {};
  std::uint32_t length = 0, type = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  std::memcpy(&type, bytes.data() + 16, 4);
  if (type != 0x4E4F534A || length > bytes.size() - 20) return {};
  return bytes.substr(20, length);
}

}  // namespace illum
