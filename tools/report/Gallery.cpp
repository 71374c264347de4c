#include "Gallery.hpp"

#include "render/Renderer.hpp"
#include "util/Errors.hpp"

#include <sys/stat.h>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>

namespace illum::report {

Gallery::Gallery(std::filesystem::path outDir) : outDir_(std::move(outDir)) {
  try {
    makeFolders(outDir_ / "report");
    outputs_.plan(outDir_ / "report.md");  // before the images, which take a while
  } catch (const Error&) {
    removeCreatedDirs();
    throw;
  }
}

// Makes the missing folders of `dir`, one at a time from the top, keeping each it made (deepest
// first) to remove again if the report fails: only those, and only while empty. A path that exists
// in any form, a dangling link included, is never made, replaced or removed.
void Gallery::makeFolders(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::vector<fs::path> missing;
  std::error_code ec;
  for (auto d = dir; !d.empty(); d = d.parent_path()) {
    const auto status = fs::symlink_status(d, ec);
    if (fs::is_symlink(status) && !fs::exists(fs::status(d, ec)))
      throw Error("cannot create '" + dir.string() + "': '" + d.string() +
                  "' is a symbolic link to '" + fs::read_symlink(d, ec).string() +
                  "', which does not exist");
    if (fs::exists(status)) break;
    missing.push_back(d);
    if (d == d.parent_path()) break;
  }
  for (auto d = missing.rbegin(); d != missing.rend(); ++d) {
    const fs::path parent = d->parent_path().empty() ? fs::path(".") : d->parent_path();
    struct stat s {};
    // The mode bits are honoured for root too, as OutputFiles honours them.
    if (::stat(parent.c_str(), &s) == 0 && (s.st_mode & 0222) == 0)
      throw Error("cannot create '" + d->string() + "': its folder '" + parent.string() +
                  "' is read-only");
    if (::mkdir(d->c_str(), 0777) != 0)
      throw Error("cannot create '" + d->string() + "': " + std::strerror(errno));
    createdDirs_.insert(createdDirs_.begin(), *d);
  }
  if (!fs::is_directory(dir, ec)) throw Error("cannot create '" + dir.string() + "': not a folder");
}

Gallery::~Gallery() {
  if (saved_) return;
  outputs_.discard();
  removeCreatedDirs();
}

void Gallery::removeCreatedDirs() const {
  std::error_code ec;
  for (const auto& dir : createdDirs_) std::filesystem::remove(dir, ec);
}

namespace {
// File names from captions: lower case letters, digits, '-' and '_' only.
std::string link(const std::string& name) {
  std::string file;
  for (const char c : name)
    file += std::isalnum(static_cast<unsigned char>(c)) || c == '-'
                ? static_cast<char>(std::tolower(c))
                : '_';
  return "report/" + file + ".png";
}
}  // namespace

Gallery::Shot Gallery::shot(const std::string& name, const Scene& scene,
                            const RenderSettings& settings) {
  outputs_.protect(scene.inputs);  // an image of the report never replaces a file it reads
  Renderer renderer(scene, settings);
  renderer.render();
  Shot s{renderer.readHdr(), renderer.readLdr(), link(name)};
  outputs_.write(outDir_ / s.link, encodePng(s.ldr));
  written_.push_back(s.link);
  return s;
}

std::string Gallery::difference(const std::string& name, const LdrImage& a, const LdrImage& b,
                                int gain) {
  LdrImage d{a.width, a.height, std::vector<std::uint8_t>(a.rgb.size())};
  for (std::size_t i = 0; i < a.rgb.size(); ++i)
    d.rgb[i] =
        static_cast<std::uint8_t>(std::min(255, gain * std::abs(int(a.rgb[i]) - int(b.rgb[i]))));
  const std::string file = link(name);
  outputs_.write(outDir_ / file, encodePng(d));
  written_.push_back(file);
  return file;
}

double Gallery::medianMs(const Scene& scene, const RenderSettings& settings, int frames) {
  Renderer renderer(scene, settings);
  renderer.render();  // compiles the shaders
  glFinish();
  std::vector<double> ms;
  for (int i = 0; i < frames; ++i) {
    const auto start = std::chrono::steady_clock::now();
    renderer.render();
    glFinish();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

void Gallery::images(const std::vector<std::pair<std::string, std::string>>& captionedLinks) {
  std::string header = "|", rule = "|", row = "|";
  for (const auto& [caption, link] : captionedLinks) {
    header += " " + caption + " |";
    rule += "---|";
    row += " ![" + caption + "](" + link + ") |";
  }
  text << header << "\n" << rule << "\n" << row << "\n\n";
}

void Gallery::save() {
  outputs_.write(outDir_ / "report.md", text.str());
  outputs_.commit();
  saved_ = true;
}

}  // namespace illum::report
