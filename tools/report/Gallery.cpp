#include "Gallery.hpp"

#include "render/Renderer.hpp"
#include "util/Errors.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>

namespace illum::report {

Gallery::Gallery(std::filesystem::path outDir) : outDir_(std::move(outDir)) {
  // The folders it makes go again if the report fails (only when empty: nothing else is ever
  // removed).
  for (auto dir = outDir_ / "report"; !dir.empty() && !std::filesystem::exists(dir);
       dir = dir.parent_path())
    createdDirs_.push_back(dir);
  try {
    std::error_code ec;
    std::filesystem::create_directories(outDir_ / "report", ec);
    if (ec) throw Error("cannot create '" + (outDir_ / "report").string() + "': " + ec.message());
    outputs_.plan(outDir_ / "report.md");  // before the images, which take a while
  } catch (const Error&) {
    removeCreatedDirs();
    throw;
  }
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
