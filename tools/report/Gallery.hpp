#pragma once
#include "image/Image.hpp"
#include "render/RenderSettings.hpp"
#include "scene/Scene.hpp"

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace illum::report {

// The report being written: its Markdown text and the images it renders into OUT_DIR/report/.
class Gallery {
public:
  explicit Gallery(std::filesystem::path outDir);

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
  void save() const;  // writes report.md

private:
  std::filesystem::path outDir_;
  std::vector<std::string> written_;
};

}  // namespace illum::report
