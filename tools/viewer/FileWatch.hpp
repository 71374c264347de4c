#pragma once
#include <filesystem>
#include <vector>

namespace illum::viewer {

// Tells when files change on disk: a modification time or size that differs, a file that appears
// or goes. Polled by the viewer once a frame (a stat per file).
class FileWatch {
public:
  FileWatch() = default;
  explicit FileWatch(std::vector<std::filesystem::path> files);
  // Whether any file differs from when it was last seen; the change is then taken as seen.
  bool changed();
  const std::vector<std::filesystem::path>& files() const { return files_; }

  // Every shader file under `folder` (.vert, .frag, .comp, .glsl, .h).
  static std::vector<std::filesystem::path> shaderFiles(const std::filesystem::path& folder);

private:
  struct Stamp {
    std::filesystem::file_time_type time{};
    std::uintmax_t size = 0;
    bool exists = false;
    bool operator==(const Stamp&) const = default;
  };
  static Stamp stamp(const std::filesystem::path& file);
  std::vector<std::filesystem::path> files_;
  std::vector<Stamp> stamps_;
};

}  // namespace illum::viewer
