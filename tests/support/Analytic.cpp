#include "support/Analytic.hpp"

#include "render/Renderer.hpp"

#include <cmath>

namespace illum::test {

using glm::dvec3;

reference::Surface referenceSurface(const Material& m, const RenderSettings& settings,
                                    const dvec3& p, const dvec3& n) {
  reference::Surface s;
  s.p = p;
  s.n = n;
  s.kd = dvec3(m.diffuseFactor());
  s.ka = m.ka ? dvec3(*m.ka) : s.kd;
  s.ks = m.ks ? dvec3(*m.ks) : glm::mix(dvec3(0.04), s.kd, static_cast<double>(m.metallic));
  s.emissive = dvec3(m.emissive);
  s.shininess = m.specularExponent();
  s.metallic = m.metallic;
  s.roughness = m.roughness;
  s.model =
      static_cast<reference::Model>(static_cast<int>(settings.model.value_or(m.shadingModel())));
  s.toonBands = m.toonBands;
  s.toonSpecular = settings.toonSpecular;
  return s;
}

reference::Incident referenceIncident(const Light& light, const dvec3& p, float cutoff) {
  if (const auto* d = std::get_if<DirectionalLight>(&light.kind))
    return reference::directionalLight(dvec3(d->direction),
                                       dvec3(d->color) * static_cast<double>(d->intensity));
  if (const auto* s = std::get_if<SpotLight>(&light.kind))
    return reference::spotLight(p, dvec3(s->position),
                                reference::safeNormalize(dvec3(s->direction)),
                                dvec3(s->color) * static_cast<double>(s->intensity),
                                s->effectiveRange(cutoff), s->innerCone, s->outerCone, s->exponent);
  const auto& pt = std::get<PointLight>(light.kind);
  return reference::pointLight(p, dvec3(pt.position),
                               dvec3(pt.color) * static_cast<double>(pt.intensity),
                               pt.effectiveRange(cutoff));
}

HdrImage referenceImage(const Scene& scene, const RenderSettings& settings, float distance) {
  return referenceImage(scene, settings, PlaneGeometry{dvec3(0, 0, -distance), dvec3(0, 0, 1)});
}

HdrImage referenceImage(const Scene& scene, const RenderSettings& settings,
                        const PlaneGeometry& plane) {
  HdrImage image{
      settings.width, settings.height,
      std::vector<float>(static_cast<std::size_t>(settings.width) * settings.height * 3)};
  const double aspect = static_cast<double>(settings.width) / settings.height;
  const double t = std::tan(static_cast<double>(scene.camera->yfov) / 2.0);
  // An orthographic camera's rays are parallel, from the image plane through z = 0.
  const std::optional<double> ymag = scene.camera->ymag;
  for (int y = 0; y < settings.height; ++y)
    for (int x = 0; x < settings.width; ++x) {
      // The ray through the centre of pixel (x, y), row 0 at the top, meets the plane at p.
      const double ndcX = (x + 0.5) / settings.width * 2.0 - 1.0;
      const double ndcY = 1.0 - (y + 0.5) / settings.height * 2.0;
      const dvec3 origin = ymag ? dvec3(ndcX * *ymag * aspect, ndcY * *ymag, 0.0) : dvec3(0.0);
      const dvec3 ray = ymag ? dvec3(0.0, 0.0, -1.0) : dvec3(ndcX * t * aspect, ndcY * t, -1.0);
      const double along =
          glm::dot(plane.normal, plane.point - origin) / glm::dot(plane.normal, ray);
      if (!(along > 0.0)) continue;
      const dvec3 p = origin + ray * along;
      // the side facing the eye
      const dvec3 n = plane.shading                     ? *plane.shading
                      : glm::dot(plane.normal, p) < 0.0 ? plane.normal
                                                        : -plane.normal;
      const dvec3 L = referenceRadiance(scene, settings, p, n);
      for (int c = 0; c < 3; ++c) image.at(x, y)[c] = static_cast<float>(L[c]);
    }
  return image;
}

dvec3 referenceRadiance(const Scene& scene, const RenderSettings& settings, const dvec3& p,
                        const dvec3& n) {
  const dvec3 La = dvec3(settings.ambient.value_or(scene.ambient.value_or(glm::vec3(0.03f))));
  const reference::Surface s = referenceSurface(scene.materials[0], settings, p, n);
  dvec3 L = reference::unlitRadiance(s, La);
  for (const auto& light : scene.lights) {
    const auto terms = reference::lightTerms(s, referenceIncident(light, p, settings.cutoff));
    L += terms.diffuse + terms.specular;
  }
  return L;
}

RenderSettings exactSettings(int width, int height, View view) {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.view = view;
  s.hdrFormat = GL_RGBA32F;
  return s;
}

HdrImage renderHdr(const Scene& scene, const RenderSettings& settings) {
  Renderer renderer(scene, settings);
  renderer.render();
  return renderer.readHdr();
}

LdrImage renderLdr(const Scene& scene, const RenderSettings& settings) {
  Renderer renderer(scene, settings);
  renderer.render();
  return renderer.readLdr();
}

RelativeError relativeError(const HdrImage& gl, const HdrImage& ref, double floor) {
  RelativeError e;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const double g = gl.at(x, y)[c], r = ref.at(x, y)[c];
        const double rel = std::isfinite(g) ? std::abs(g - r) / (std::abs(r) + floor) : 1e30;
        if (rel > e.worst) e = {rel, x, y, g, r};
      }
  return e;
}

}  // namespace illum::test
