// Embedding illum in a program of your own: load a scene, add lights in C++, render, time the
// frames. Scatters N coloured point lights over a scene and reports the frame time for each N
// (glFinish and a steady clock: llvmpipe's timer queries under-read). A benchmark, not a test;
// `illum bench` will grow out of it.
//
//   illum_light_sweep SCENE [WxH] [N,N,...] [frames] [PATH] [volumes|fullscreen|tiled]
//   e.g. illum_light_sweep samples/spot_and_sun.gltf 1280x720 1,64,512 10
#include "context/Context.hpp"
#include "render/Renderer.hpp"
#include "scene/GltfLoader.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>

using namespace illum;

int main(int argc, char** argv) try {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: %s SCENE [WxH] [N,N,...] [frames] [PATH] [volumes|fullscreen|tiled]\n",
                 argv[0]);
    return 2;
  }
  const Scene base = loadGltf(argv[1]);
  RenderSettings settings;
  if (argc > 2) std::sscanf(argv[2], "%dx%d", &settings.width, &settings.height);
  std::vector<int> counts = {1, 64, 512};
  if (argc > 3) {
    counts.clear();
    std::stringstream list(argv[3]);
    for (std::string n; std::getline(list, n, ',');) counts.push_back(std::stoi(n));
  }
  const int frames = argc > 4 ? std::max(1, std::atoi(argv[4])) : 10;
  if (argc > 5) settings.path = parsePath(argv[5]);
  if (argc > 6) settings.lighting = parseLighting(argv[6]);

  const auto context = Context::create(Context::Backend::OSMesa);
  std::printf("# %s, %dx%d, %s path (%s lighting), %s, median of %d frames after one warm-up\n",
              argv[1], settings.width, settings.height, toString(settings.path),
              toString(settings.lighting), context->renderer().c_str(), frames);
  std::printf("%8s %12s %12s %14s %12s\n", "lights", "median ms", "min ms", "pixel-lights",
              "ns/extra pair");
  const Bounds bounds = base.bounds();
  std::vector<double> first;  // median ms and pairs of the first row
  for (const int n : counts) {
    Scene scene = base;
    scene.lights.clear();
    LightGenerator lights;  // n seeded coloured point lights in the lower half of the scene's box
    lights.count = n;
    lights.seed = 1234;
    lights.min = glm::mix(bounds.min, bounds.max, glm::vec3(0.0f, 0.1f, 0.0f));
    lights.max = glm::mix(bounds.min, bounds.max, glm::vec3(1.0f, 0.5f, 1.0f));
    lights.range = bounds.radius() * 0.2f;  // each light reaches a fifth of the scene
    lights.intensity = 0.5f * *lights.range * *lights.range;
    lights.colorSpread = 0.7f;
    generateLights(scene, lights);
    Renderer renderer(scene, settings);
    std::vector<double> ms;
    for (int f = 0; f <= frames; ++f) {
      const auto start = std::chrono::steady_clock::now();
      renderer.render();
      glFinish();
      if (f > 0)
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
    }
    std::sort(ms.begin(), ms.end());
    // The light-count view counts the pixel-light pairs the volumes make the lighting pass shade.
    RenderSettings counting = settings;
    // what the volumes cover; forward shades every pixel-light pair
    counting.path = RenderPath::Deferred;
    counting.lighting = Lighting::Volumes;
    counting.view = View::LightCount;
    Renderer counter(scene, counting);
    counter.render();
    double pairs = 0.0;
    const HdrImage counts = counter.readHdr();
    for (std::size_t i = 0; i < counts.rgb.size(); i += 3) pairs += counts.rgb[i];
    // What each pair beyond the first row's costs: the fixed passes (G-buffer, tone map) cancel
    // out.
    const double median = ms[ms.size() / 2];
    if (first.empty()) first = {median, pairs};
    const double perPair = pairs > first[1] ? (median - first[0]) * 1e6 / (pairs - first[1]) : 0.0;
    std::printf("%8d %12.1f %12.1f %14.0f %12.1f\n", n, median, ms.front(), pairs, perPair);
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "illum_light_sweep: error: %s\n", e.what());
  return 1;
}
