#pragma once
#include "image/Image.hpp"
#include "render/Renderer.hpp"
#include "scene/Scene.hpp"

#include <vector>

namespace illum::bench {

// A frame's shadows as exact visibility makes them (docs/lighting.md, "Shadows"), to measure shadow
// maps against. Each casting light's unshadowed radiance L_k comes from the GL (the light alone,
// minus the frame without lights), so the exact image is the unshadowed frame less
// (1 - V_exact,k) L_k at every pixel, V_exact,k from a ray per pixel and light
// (reference::SceneRays), cast from the surface the pixel's centre sees.
struct ShadowTruth {
  HdrImage open;   // no shadows
  HdrImage exact;  // exact visibility
  // Per pixel: the casting lights' unshadowed radiance (all channels summed), and the share of it
  // exact visibility lets through (V averaged over the casting lights, weighted by their L_k).
  std::vector<double> casting, visible;
};
// `settings` are the measured frame's (size, path); the truth is rendered forward in RGBA32F.
ShadowTruth shadowTruth(const Scene& scene, const RenderSettings& settings);

struct ShadowError {
  double wrongFraction;  // of the pixels a casting light reaches: |V - V_exact| > 0.5
  double psnr;           // of the shadowed image against the exact one (HDR, the exact peak)
};
// V of a shadowed frame is its share of the casting lights' radiance: 1 - (open - shadowed) / L.
ShadowError shadowError(const ShadowTruth& truth, const HdrImage& shadowed);

}  // namespace illum::bench
