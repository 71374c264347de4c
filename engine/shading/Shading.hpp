#pragma once
// The formulas of docs/lighting.md in double precision: the CPU reference that GL output is tested
// against. shaders/common/lighting.glsl is the same code in GLSL; change both or neither.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace illum::reference {

using glm::dvec3;

enum class Model { Phong, BlinnPhong, Toon, Pbr };

struct Surface {
  dvec3 p;           // view-space position
  dvec3 n;           // unit normal, facing the viewer's side
  dvec3 kd, ks, ka;  // rho_d, rho_s, rho_a; pbr: kd is the base colour rho, ks unused
  dvec3 emissive{0.0};
  double shininess = 1.0;                  // already clamped to [1, 10000]
  double metallic = 0.0, roughness = 1.0;  // pbr's, as the material gives them
  Model model = Model::Phong;
  int toonBands = 4;
  bool toonSpecular = true;
};

// The light as it reaches p: unit direction toward it and its colour there (Lk =
// colour·I·att·spot), and its visibility V there (shading/Visibility.hpp; 1 for a light that casts
// no shadow).
struct Incident {
  dvec3 l;
  dvec3 radiance;
  double visibility = 1.0;
};

inline dvec3 safeNormalize(const dvec3& x) {
  return x / std::sqrt(std::max(glm::dot(x, x), 1e-12));
}

inline double attenuation(double d, double range) {
  const double q = std::pow(d / range, 4.0);
  return std::clamp(1.0 - q, 0.0, 1.0) / std::max(d * d, 1e-8);
}

inline double spotFactor(double cd, double scale, double offset, double exponent) {
  const double t = std::clamp(cd * scale + offset, 0.0, 1.0);
  return t * t * (exponent > 0.0 ? std::pow(std::max(cd, 0.0), exponent) : 1.0);
}

inline double coneScale(double inner, double outer) {
  return 1.0 / std::max(1e-3, std::cos(inner) - std::cos(outer));
}
inline double coneOffset(double inner, double outer) {
  return -std::cos(outer) * coneScale(inner, outer);
}

inline Incident pointLight(const dvec3& p, const dvec3& lightPos, const dvec3& radiance,
                           double range) {
  const dvec3 toLight = lightPos - p;
  const double d = glm::length(toLight);
  return {safeNormalize(toLight), radiance * attenuation(d, range)};
}

inline Incident spotLight(const dvec3& p, const dvec3& lightPos, const dvec3& spotDir,
                          const dvec3& radiance, double range, double inner, double outer,
                          double exponent) {
  Incident in = pointLight(p, lightPos, radiance, range);
  const double cd = glm::dot(spotDir, -in.l);
  in.radiance *= spotFactor(cd, coneScale(inner, outer), coneOffset(inner, outer), exponent);
  return in;
}

inline Incident directionalLight(const dvec3& direction, const dvec3& radiance) {
  return {safeNormalize(-direction), radiance};
}

struct Terms {
  dvec3 diffuse{0.0};
  dvec3 specular{0.0};
};

// glTF's metallic-roughness BRDF times n·l, split as (1 - F) c_diff/pi (diffuse) and F D Vis
// (specular), exactly as docs/lighting.md writes it.
inline Terms pbr(const Surface& s, const Incident& in, const dvec3& v) {
  constexpr double pi = 3.14159265358979323846;
  const auto unit = [](double x) { return std::clamp(x, 0.0, 1.0); };
  const dvec3 h = safeNormalize(in.l + v);
  const double nl = unit(glm::dot(s.n, in.l)), nv = unit(glm::dot(s.n, v));
  const double nh = unit(glm::dot(s.n, h)), vh = unit(glm::dot(v, h));
  const double r = std::clamp(s.roughness, 0.03, 1.0), alpha = r * r, a2 = alpha * alpha;
  const dvec3 cdiff = s.kd * (1.0 - s.metallic);
  const dvec3 f0 = glm::mix(dvec3(0.04), s.kd, s.metallic);
  const dvec3 f = f0 + (1.0 - f0) * std::pow(1.0 - vh, 5.0);
  const double q = nh * nh * (a2 - 1.0) + 1.0, d = a2 / (pi * q * q);
  const double sum =
      nl * std::sqrt(nv * nv * (1.0 - a2) + a2) + nv * std::sqrt(nl * nl * (1.0 - a2) + a2);
  const double vis = sum > 0.0 ? 0.5 / sum : 0.0;
  return {in.radiance * (1.0 - f) * cdiff / pi * nl, in.radiance * f * d * vis * nl};
}

// One light's diffuse and specular contribution (already multiplied by Lk and the material
// colours).
inline Terms shade(const Surface& s, const Incident& in) {
  const dvec3 e = safeNormalize(-s.p);
  const double ndotl = glm::dot(s.n, in.l);
  if (ndotl <= 0.0) return {};  // nothing, and no specular, behind the terminator
  if (s.model == Model::Pbr) return pbr(s, in, e);
  double k = ndotl;
  double spec = 0.0;
  const dvec3 h = safeNormalize(in.l + e);
  switch (s.model) {
    case Model::Phong: {
      const dvec3 r = 2.0 * ndotl * s.n - in.l;
      spec = std::pow(std::max(glm::dot(r, e), 0.0), s.shininess);
      break;
    }
    case Model::BlinnPhong: spec = std::pow(std::max(glm::dot(s.n, h), 0.0), s.shininess); break;
    case Model::Toon:
      k = std::ceil(k * s.toonBands) / s.toonBands;
      spec = s.toonSpecular && std::pow(std::max(glm::dot(s.n, h), 0.0), s.shininess) >= 0.5 ? 1.0
                                                                                             : 0.0;
      break;
    case Model::Pbr: break;  // above
  }
  return {in.radiance * s.kd * k, in.radiance * s.ks * spec};
}

// One light's terms at s, as every technique forms them (shaders/common/light_terms.glsl): Lk
// times its visibility.
inline Terms lightTerms(const Surface& s, const Incident& in) {
  const Terms t = shade(s, in);
  return {t.diffuse * in.visibility, t.specular * in.visibility};
}

// What lights s before any light does: its emission and the ambient La.
inline dvec3 unlitRadiance(const Surface& s, const dvec3& La) { return s.emissive + s.ka * La; }

}  // namespace illum::reference
