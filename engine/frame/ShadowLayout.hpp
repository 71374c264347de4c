#pragma once
#include "frame/RenderSettings.hpp"
#include "scene/Light.hpp"
#include "shared/bindings.h"

#include <string>
#include <vector>

namespace illum {

// Which lights cast shadows and where their maps lie: one depth array holds every map, a light's
// maps at consecutive layers. A directional light has one layer per cascade, a spot one perspective
// map (a cube, 6 layers, where its cone is too wide for one), a point light a cube. Built from the
// scene's lights and the settings, without a GL context, so `illum info` and the renderer agree.
struct ShadowLayout {
  struct Caster {
    int light;       // index into the scene's lights
    int firstLayer;  // its first map
    int layers;      // cascades, 1 or 6
    bool operator==(const Caster&) const = default;
  };
  std::vector<Caster> casters;
  int layers = 0;  // in all
  // Lights that ask to cast but do not, and why (past a bound): logged, and listed by `illum info`.
  std::vector<std::string> dropped;

  // Past these a casting light is dropped with a warning; the maps' bytes are an error past theirs.
  static constexpr int kMaxCasters = 16;
  static constexpr int kMaxLayers = SHADOW_LAYERS_MAX;
  static constexpr double kMaxBytes = 1024.0 * (1 << 20);
  // A spot wider than this gets a cube: a single perspective map's field of view would pass 140
  // degrees, where its texels stretch.
  static constexpr float kWidestSpotMap = 1.2f;

  // Throws Error for maps over kMaxBytes.
  static ShadowLayout of(const std::vector<Light>& lights, const ShadowSettings& settings);
  static int layersOf(const Light& light, const ShadowSettings& settings);
  int firstLayerOf(int light) const;  // -1: it casts none
  bool operator==(const ShadowLayout&) const = default;
};

}  // namespace illum
