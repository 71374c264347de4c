#pragma once
#include "scene/Scene.hpp"

namespace illum {

// docs/lighting.md, "A scene without lights": most glTF files carry no light, and every viewer
// lights them. A scene with no light at all (none fixed, no generator, no sun) gets one directional
// light, white, intensity 1, along the view-space normalize(1, -1, -2) (from above left, behind the
// viewer) and fixed to the camera. Returns whether it was added (never where `scene.defaultLight`
// is false).
bool addDefaultLight(Scene& scene);

inline constexpr const char* kDefaultLightName = "default light";

}  // namespace illum
