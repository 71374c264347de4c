#include "ShadowError.hpp"

#include "image/ImageMetrics.hpp"
#include "shading/Visibility.hpp"

#include <algorithm>
#include <glm/matrix.hpp>

namespace illum::bench {

namespace {

HdrImage render(const Scene& scene, const RenderSettings& settings, const Camera& camera) {
  Renderer r(scene, settings);
  r.setCamera(camera);
  r.render();
  return r.readHdr();
}

double sum(const HdrImage& image, std::size_t pixel) {
  return image.rgb[3 * pixel] + image.rgb[3 * pixel + 1] + image.rgb[3 * pixel + 2];
}

}  // namespace

ShadowTruth shadowTruth(const Scene& scene, const RenderSettings& measured) {
  RenderSettings s = measured;
  s.path = RenderPath::Forward;
  s.hdrFormat = GL_RGBA32F;
  s.shadows.enabled = false;
  const Camera camera = Renderer(scene, s).camera();
  ShadowTruth t{render(scene, s, camera), {}, {}, {}};
  t.exact = t.open;
  const std::size_t pixels = static_cast<std::size_t>(s.width) * s.height;
  t.casting.assign(pixels, 0.0);
  t.visible.assign(pixels, 0.0);
  Scene dark = scene;  // emission and ambient alone
  dark.lights.clear();
  dark.defaultLight = false;
  const HdrImage unlit = render(dark, s, camera);

  // The surface each pixel's centre sees, in the world.
  const reference::SceneRays rays(scene);
  const glm::dmat4 toWorld = glm::inverse(
      glm::dmat4(camera.projection(static_cast<float>(s.width) / s.height)) * camera.view());
  std::vector<std::optional<glm::dvec3>> seen(pixels);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const glm::dvec2 ndc((x + 0.5) / s.width * 2.0 - 1.0, 1.0 - (y + 0.5) / s.height * 2.0);
      const glm::dvec4 a = toWorld * glm::dvec4(ndc, -1.0, 1.0),
                       b = toWorld * glm::dvec4(ndc, 1.0, 1.0);
      const glm::dvec3 from(a / a.w), to(b / b.w);
      if (const auto hit = rays.nearest(from, glm::normalize(to - from)))
        seen[static_cast<std::size_t>(y * s.width + x)] = hit->p;
    }
  for (const Light& light : scene.lights) {
    if (!light.castShadows) continue;
    Scene alone = scene;
    alone.lights = {light};
    const HdrImage lit = render(alone, s, camera);
    for (std::size_t i = 0; i < pixels; ++i) {
      if (!seen[i]) continue;
      const double v = rays.visibility(light, *seen[i]);
      for (int c = 0; c < 3; ++c) {
        const double k = std::max(0.0f, lit.rgb[3 * i + c] - unlit.rgb[3 * i + c]);
        t.exact.rgb[3 * i + c] -= static_cast<float>((1.0 - v) * k);
        t.casting[i] += k;
        t.visible[i] += v * k;
      }
    }
  }
  return t;
}

ShadowError shadowError(const ShadowTruth& t, const HdrImage& shadowed) {
  double peak = 1e-6;
  for (float v : t.exact.rgb) peak = std::max(peak, static_cast<double>(v));
  std::size_t reached = 0, wrong = 0;
  for (std::size_t i = 0; i < t.casting.size(); ++i) {
    if (t.casting[i] < 1e-3 * peak) continue;  // no casting light here to be wrong about
    ++reached;
    const double v = 1.0 - (sum(t.open, i) - sum(shadowed, i)) / t.casting[i];
    wrong += std::abs(v - t.visible[i] / t.casting[i]) > 0.5;
  }
  return {reached ? static_cast<double>(wrong) / static_cast<double>(reached) : 0.0,
          compareImages(shadowed, t.exact, peak).psnr};
}

}  // namespace illum::bench
