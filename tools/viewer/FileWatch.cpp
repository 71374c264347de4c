#include "FileWatch.hpp"

#include <algorithm>
#include <set>

namespace illum::viewer {

namespace fs = std::filesystem;

FileWatch::FileWatch(std::vector<fs::path> files) : files_(std::move(files)) {
  for (const auto& f : files_) stamps_.push_back(stamp(f));
}

FileWatch::Stamp FileWatch::stamp(const fs::path& file) {
  std::error_code ec;
  const auto status = fs::status(file, ec);
  if (ec || !fs::is_regular_file(status)) return {};
  Stamp s{fs::last_write_time(file, ec), fs::file_size(file, ec), true};
  return ec ? Stamp{} : s;
}

bool FileWatch::changed() {
  bool any = false;
  for (std::size_t i = 0; i < files_.size(); ++i)
    if (Stamp now = stamp(files_[i]); !(now == stamps_[i])) stamps_[i] = now, any = true;
  return any;
}

std::vector<fs::path> FileWatch::shaderFiles(const fs::path& folder) {
  static const std::set<std::string> kExtensions{".vert", ".frag", ".comp", ".glsl", ".h"};
  std::vector<fs::path> files;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec) && kExtensions.count(it->path().extension().string()))
      files.push_back(it->path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace illum::viewer
