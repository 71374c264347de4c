#include "frame/ShadowLayout.hpp"

#include "util/Errors.hpp"

#include <fmt/format.h>

namespace illum {

int ShadowLayout::layersOf(const Light& light, const ShadowSettings& settings) {
  if (light.type() == LIGHT_DIRECTIONAL) return settings.cascades;
  const auto* spot = std::get_if<SpotLight>(&light.kind);
  return spot && spot->outerCone <= kWidestSpotMap ? 1 : 6;
}

ShadowLayout ShadowLayout::of(const std::vector<Light>& lights, const ShadowSettings& settings) {
  ShadowLayout s;
  if (!settings.enabled) return s;
  for (std::size_t i = 0; i < lights.size(); ++i) {
    if (!lights[i].castShadows) continue;
    const int layers = layersOf(lights[i], settings);
    if (static_cast<int>(s.casters.size()) == kMaxCasters || s.layers + layers > kMaxLayers) {
      s.dropped.push_back(
          fmt::format("light '{}' casts no shadow: past {} casting lights or {} shadow-map layers",
                      lights[i].name, kMaxCasters, kMaxLayers));
      continue;
    }
    s.casters.push_back({static_cast<int>(i), s.layers, layers});
    s.layers += layers;
  }
  const double bytes = 4.0 * settings.resolution * settings.resolution * s.layers;
  if (bytes > kMaxBytes)
    throw Error(
        fmt::format("shadow maps of {0}x{0} texels for {1} layers would take {2:.0f} MiB, "
                    "over the limit of {3:.0f} MiB (lower --shadow-resolution)",
                    settings.resolution, s.layers, bytes / (1 << 20), kMaxBytes / (1 << 20)));
  return s;
}

int ShadowLayout::firstLayerOf(int light) const {
  for (const Caster& c : casters)
    if (c.light == light) return c.firstLayer;
  return -1;
}

}  // namespace illum
