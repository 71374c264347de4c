#pragma once
#include "frame/RenderSettings.hpp"
#include "image/Image.hpp"
#include "scene/Scene.hpp"
#include "util/OutputFiles.hpp"

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace illum::report {

// The report being written: its Markdown text and the images it renders into OUT_DIR/report/, all
// written as one OutputFiles transaction that save() commits (a failure leaves no image and no
// folder).
class Gallery {
public:
  explicit Gallery(std::filesystem::path outDir);
  ~Gallery();

  struct Shot {
    HdrImage hdr;
    LdrImage ldr;
    std::string link;  // relative to report.md
  };
  // Renders one frame of `scene` and writes it as report/NAME.png.
  Shot shot(const std::string& name, const Scene& scene, const RenderSettings& settings);
  // |a - b| x gain as report/NAME.png.
  std::string difference(const std::string& name, const LdrImage& a, const LdrImage& b, int gain);
  // Median wall time of `frames` frames after a warm-up (glFinish and a steady clock).
  static double medianMs(const Scene& scene, const RenderSettings& settings, int frames);

  // A Markdown table whose one row shows the images under their captions.
  void images(const std::vector<std::pair<std::string, std::string>>& captionedLinks);
  std::ostringstream text;

  const std::vector<std::string>& written() const { return written_; }
  void save();  // writes report.md and commits every file

private:
  void makeFolders(const std::filesystem::path& dir);
  void removeCreatedDirs() const;
  std::filesystem::path outDir_;
  std::vector<std::string> written_;
  OutputFiles outputs_;
  std::vector<std::filesystem::path> createdDirs_;  // deepest first
  bool saved_ = false;
};

}  // namespace illum::report
