#pragma once
#include "frame/RenderSettings.hpp"
#include "image/Image.hpp"
#include "scene/Scene.hpp"
#include "shading/Shading.hpp"
#include "support/Scenes.hpp"

#include <optional>

namespace illum::test {

// A plane through `point` with unit normal `normal` (world = view space), as the reference sees it;
// `shading`, where set, is the normal it is shaded with (a normal map's), on the side facing the
// eye.
struct PlaneGeometry {
  glm::dvec3 point, normal;
  std::optional<glm::dvec3> shading = std::nullopt;
};

// The scene's plane shaded by the double-precision reference of docs/lighting.md at every pixel
// centre (row 0 at the top), with the settings' size, model override, ambient and cutoff; 0 where a
// ray misses it.
HdrImage referenceImage(const Scene& scene, const RenderSettings& settings,
                        const PlaneGeometry& plane);
HdrImage referenceImage(const Scene& scene, const RenderSettings& settings, float distance);

// A small frame with an RGBA32F HDR target, so the G-buffer's own precision is the only rounding
// left.
RenderSettings exactSettings(int width, int height, View view = View::Final);
HdrImage renderHdr(const Scene& scene, const RenderSettings& settings);
LdrImage renderLdr(const Scene& scene, const RenderSettings& settings);

// The worst relative error max(|gl - ref| / (|ref| + floor)) over all pixels and channels.
struct RelativeError {
  double worst = 0.0;
  int x = 0, y = 0;
  double gl = 0.0, ref = 0.0;
};
RelativeError relativeError(const HdrImage& gl, const HdrImage& ref, double floor);

// How close a path's image must come to the reference: forward shades in fp32 from fp32 inputs (a
// few ulps through pow and the attenuation); deferred reads RGBA16F G-buffer channels, whose
// roundings multiply (AnalyticGLTest measures both).
inline double referenceTolerance(RenderPath path) {
  return path == RenderPath::Forward ? 5e-5 : 2.5e-3;
}

// The reference's Surface for a material at a point (the per-pixel rule of docs/lighting.md, no
// texture). docs/lighting.md's radiance at one point of the scene's material (emissive, ambient and
// every light).
glm::dvec3 referenceRadiance(const Scene& scene, const RenderSettings& settings,
                             const glm::dvec3& p, const glm::dvec3& n);

reference::Surface referenceSurface(const Material& m, const RenderSettings& settings,
                                    const glm::dvec3& p, const glm::dvec3& n);
reference::Incident referenceIncident(const Light& light, const glm::dvec3& p, float cutoff);

}  // namespace illum::test
