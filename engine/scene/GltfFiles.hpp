#pragma once
#include "scene/SceneLimits.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace tinygltf {
class TinyGLTF;
}

namespace illum {

// The files one glTF may read, and those it has read: tinygltf's file callbacks and image loader go
// through this. tinygltf's own callbacks expand paths with wordexp(), read a directory as a file of
// size 2^63 and read a file whole before comparing its size with the buffer's byteLength; these
// read only regular files, whose size is checked first (against byteLength for a buffer, the file
// limit for an image), by URIs relative to the glTF (in its folder or beside it:
// "../textures/x.png"), never a file of /proc, /sys or /dev, and decode an image only once its
// header's size fits the texel budget.
class GltfFiles {
public:
  GltfFiles(const std::filesystem::path& gltf, const nlohmann::json& root, SceneBudget& budget,
            std::vector<std::filesystem::path>& inputs);
  void install(tinygltf::TinyGLTF& loader);

  // Why `path` may not be read (empty if it may); sets `size`.
  std::string problem(const std::string& path, std::uint64_t& size) const;
  // Adds `why` to tinygltf's message and returns false (a callback's answer). The first file or
  // image refused is kept: tinygltf turns a refused image into a warning, and the loader reports it
  // as the error it is.
  bool refuse(const std::string& why, std::string* err);
  const std::string& refusal() const { return refusal_; }
  SceneBudget& budget() { return budget_; }
  std::vector<std::filesystem::path>& inputs() { return inputs_; }
  // What the file says of image `index`: whether a texture samples it (an image none does is never
  // checked or kept, e.g. an EXT_texture_webp source beside its PNG fallback), its mimeType, and
  // whether its texels are still to be charged (images that name one file are charged once).
  bool sampled(int index) const {
    return index >= 0 && static_cast<std::size_t>(index) < sampled_.size() && sampled_[index];
  }
  std::string mimeType(int index) const {
    return index >= 0 && static_cast<std::size_t>(index) < mimeTypes_.size() ? mimeTypes_[index]
                                                                             : "";
  }
  bool firstUse(int index);

private:
  std::vector<bool> sampled_;
  std::vector<std::string> imageUris_, mimeTypes_;
  std::set<std::string> chargedUris_;
  std::filesystem::path folder_;
  // canonical path -> its buffer's byteLength
  std::map<std::filesystem::path, std::uint64_t> bufferBytes_;
  SceneBudget& budget_;
  std::vector<std::filesystem::path>& inputs_;
  std::string refusal_;
};

// The JSON text of a .gltf, or the JSON chunk of a .glb; empty when the container is malformed
// (tinygltf then reports what is wrong with it).
std::string gltfJson(const std::string& bytes, bool binary);

}  // namespace illum
