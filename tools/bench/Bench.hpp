#pragma once
#include "frame/GBufferLayout.hpp"
#include "gl/Gl.hpp"
#include "render/Renderer.hpp"
#include "scene/Scene.hpp"

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace illum::bench {

struct Options {
  std::vector<std::string> techniques;  // forward, deferred-fullscreen, deferred-volumes,
                                        // deferred-tiled, gouraud, reference
  std::vector<int> lights;              // empty: the scene's own lights
  std::vector<std::pair<int, int>> sizes;
  std::vector<float> cutoffs;
  std::vector<GLenum> hdrFormats;  // the HDR accumulation target of each configuration
  std::vector<NormalEncoding> normals;
  std::vector<PositionEncoding> positions;
  std::vector<bool> fullLayouts;  // false: the layout derived from the scene; true: every channel
  // false: sRGB textures decoded exactly (the GPU's decode only where it measures exact); true: the
  // GPU's whatever its error (RenderSettings::gpuSrgbDecode)
  std::vector<bool> gpuSrgbDecodes{false};
  std::vector<int> supersamples{1};  // --supersample K of each configuration
  std::vector<EdgeFilter> edgeFilters{EdgeFilter::None};
  std::vector<int> anisotropies{1};  // --anisotropy of each configuration
  // The shadow settings to measure, each against exact visibility (ShadowError); empty: the
  // defaults alone, unmeasured.
  std::vector<ShadowSettings> shadows;
  int frames = 10, warmup = 2;
  // The timed frames are split over this many rounds (at most one a frame), every configuration
  // in turn in each, each after its warm-up frames.
  int rounds = 3;
  std::string clock =
      "auto";  // auto: timer queries on a GPU, glFinish + steady clock on a software renderer
};

const std::vector<std::string>& techniqueNames();

// Runs every configuration in one process (a current GL context is needed) and returns the results
// in the documented schema (docs/benchmarks.md): "illum-bench/1".
nlohmann::json run(const Scene& scene, const Options& options, const std::string& renderer);

// How `auto` times passes on this GL renderer (GL_RENDERER): glFinish on a software renderer,
// whose timer queries under-read, timer queries on a GPU.
Renderer::PassClock passClockFor(std::string_view renderer);

// Pixel-light pairs: what the deferred techniques' light-count view counts, those shaded (red) and
// those the light reaches (green); forward and the fullscreen pass shade every light at every
// covered pixel; per-vertex Gouraud has no such count (nullopt). Renders the frame once more.
struct PixelLightPairs {
  double shaded = 0.0, reached = 0.0;
};
std::optional<PixelLightPairs> countPairs(const Scene& scene, const RenderSettings& settings,
                                          Lighting lighting);

// The Markdown table of a run's results (BenchMarkdown.cpp).
std::string markdown(const nlohmann::json& results);
// An entry's shadow settings as its tables and progress lines show them: "off", or "resolution,
// PCF, cascades, slope/constant bias, normal offset".
std::string shadowKnobs(const nlohmann::json& shadows);

}  // namespace illum::bench
