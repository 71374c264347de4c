// The double-precision reference itself follows docs/lighting.md: the GL tests are only as good as
// it is.
#include "shading/Shading.hpp"

#include <gtest/gtest.h>
#include <numbers>

namespace illum::reference {
namespace {

Surface facing(Model model, double shininess = 16.0) {
  Surface s;
  s.p = dvec3(0, 0, -2);
  s.n = dvec3(0, 0, 1);
  s.kd = dvec3(0.5);
  s.ks = dvec3(1.0);
  s.ka = dvec3(0.5);
  s.shininess = shininess;
  s.model = model;
  return s;
}

TEST(ShadingTest, AttenuationIsInverseSquareWindowedToZeroAtRange) {
  EXPECT_NEAR(attenuation(0.5, 100.0), 4.0, 1e-6);  // window ~1 far inside the range
  EXPECT_DOUBLE_EQ(attenuation(10.0, 10.0), 0.0);
  EXPECT_DOUBLE_EQ(attenuation(12.0, 10.0), 0.0);
  EXPECT_NEAR(attenuation(5.0, 10.0), (1.0 - 1.0 / 16.0) / 25.0, 1e-12);
  EXPECT_TRUE(std::isfinite(attenuation(0.0, 1.0)));  // a light at the shaded point: 1e8, not Inf
}

TEST(ShadingTest, SpotConeIsOneInsideInnerZeroOutsideOuter) {
  const double inner = 0.2, outer = 0.5;
  const double scale = coneScale(inner, outer), offset = coneOffset(inner, outer);
  EXPECT_NEAR(spotFactor(std::cos(inner), scale, offset, 0.0), 1.0, 1e-12);
  EXPECT_NEAR(spotFactor(std::cos(0.1), scale, offset, 0.0), 1.0, 1e-12);
  EXPECT_NEAR(spotFactor(std::cos(outer), scale, offset, 0.0), 0.0, 1e-12);
  const double mid = spotFactor(std::cos(0.35), scale, offset, 0.0);
  EXPECT_GT(mid, 0.0);
  EXPECT_LT(mid, 1.0);
  // The seed's exponent multiplies by cd^e.
  EXPECT_NEAR(spotFactor(std::cos(0.1), scale, offset, 4.0), std::pow(std::cos(0.1), 4.0), 1e-12);
  // inner == outer (the seed's hard cut-off) is accepted: scale saturates at 1/1e-3.
  EXPECT_NEAR(coneScale(0.3, 0.3), 1000.0, 1e-9);
}

TEST(ShadingTest, PhongPeaksWhereTheReflectionMeetsTheEye) {
  const Surface s = facing(Model::Phong);
  // Light straight above the point along the normal: r = n, e = n at p = (0, 0, -2).
  const Terms t = shade(s, {dvec3(0, 0, 1), dvec3(1.0)});
  EXPECT_NEAR(t.specular.x, 1.0, 1e-12);
  EXPECT_NEAR(t.diffuse.x, 0.5, 1e-12);
  // Tilting the light 0.2 rad off the normal puts r 0.2 rad the other side, and e is the normal
  // here.
  const Terms tilted = shade(s, {dvec3(std::sin(0.2), 0, std::cos(0.2)), dvec3(1.0)});
  EXPECT_NEAR(tilted.specular.x, std::pow(std::cos(0.2), 16.0), 1e-12);
  EXPECT_NEAR(tilted.diffuse.x, 0.5 * std::cos(0.2), 1e-12);
}

// glTF's BRDF with light and eye along the normal (v·h = n·h = 1): F is F0, D = 1/(pi alpha^2) and
// Vis = 1/4, so a dielectric reflects F0 = 0.04 of the light specularly and (1 - 0.04)/pi
// diffusely; a metal's F0 is its colour and it has no diffuse at all.
TEST(ShadingTest, PbrAtNormalIncidence) {
  constexpr double pi = 3.14159265358979323846;
  Surface s = facing(Model::Pbr);
  s.kd = dvec3(1.0);
  s.metallic = 0.0;
  s.roughness = 0.5;  // alpha 0.25
  const Incident along{dvec3(0, 0, 1), dvec3(2.0)};
  Terms t = shade(s, along);
  EXPECT_NEAR(t.specular.x, 2.0 * 0.04 / (pi * 0.0625) * 0.25, 1e-12);
  EXPECT_NEAR(t.diffuse.x, 2.0 * 0.96 / pi, 1e-12);
  s.kd = dvec3(0.9, 0.6, 0.3);
  s.metallic = 1.0;
  t = shade(s, along);
  EXPECT_NEAR(t.specular.y, 2.0 * 0.6 / (pi * 0.0625) * 0.25, 1e-12);
  EXPECT_EQ(t.diffuse, dvec3(0.0));
  // Grazing, F rises toward 1 whatever F0: with l at 80 degrees and the eye along n, v·h =
  // cos(40 degrees).
  s.metallic = 0.0;
  s.kd = dvec3(1.0);
  const double a = 80.0 * pi / 180.0, vh = std::cos(a / 2.0);
  const Terms grazing = shade(s, {dvec3(std::sin(a), 0, std::cos(a)), dvec3(1.0)});
  const double f = 0.04 + 0.96 * std::pow(1.0 - vh, 5.0);
  EXPECT_NEAR(grazing.diffuse.x, (1.0 - f) / pi * std::cos(a), 1e-12);
  // roughness below 0.03 is 0.03: a mirror-like highlight stays finite
  s.roughness = 0.0;
  EXPECT_TRUE(std::isfinite(shade(s, along).specular.x));
  EXPECT_NEAR(shade(s, along).specular.x, 2.0 * 0.04 / (pi * std::pow(0.03, 4.0)) * 0.25, 1e-6);
}

TEST(ShadingTest, BlinnPhongUsesTheHalfVector) {
  const Surface s = facing(Model::BlinnPhong);
  const Terms tilted = shade(s, {dvec3(std::sin(0.2), 0, std::cos(0.2)), dvec3(1.0)});
  EXPECT_NEAR(tilted.specular.x, std::pow(std::cos(0.1), 16.0),
              1e-12);  // h is halfway: n·h = cos(0.1)
}

TEST(ShadingTest, NothingBehindTheTerminator) {
  for (Model m : {Model::Phong, Model::BlinnPhong, Model::Toon, Model::Pbr}) {
    const Surface s = facing(m);
    for (const dvec3 l : {dvec3(1, 0, 0), dvec3(0, 0.6, -0.8)}) {
      const Terms t = shade(s, {l, dvec3(1.0)});
      EXPECT_EQ(t.diffuse, dvec3(0.0));
      EXPECT_EQ(t.specular, dvec3(0.0));
    }
  }
}

TEST(ShadingTest, ToonQuantisesDiffuseIntoBandsAndStepsSpecular) {
  Surface s = facing(Model::Toon, 64.0);
  s.toonBands = 4;
  const double angle = std::acos(0.3);  // n·l = 0.3 -> ceil(1.2)/4 = 0.5
  const Terms t = shade(s, {dvec3(std::sin(angle), 0, std::cos(angle)), dvec3(1.0)});
  EXPECT_NEAR(t.diffuse.x, 0.5 * 0.5, 1e-12);
  EXPECT_EQ(t.specular.x, 0.0);  // n·h ~ 0.8 and 0.8^64 < 0.5
  const Terms peak = shade(s, {dvec3(0, 0, 1), dvec3(1.0)});
  EXPECT_EQ(peak.specular.x, 1.0);
  s.toonSpecular = false;
  EXPECT_EQ(shade(s, {dvec3(0, 0, 1), dvec3(1.0)}).specular.x, 0.0);
}

bool finite(const Terms& t) {
  for (int c = 0; c < 3; ++c)
    if (!std::isfinite(t.diffuse[c]) || !std::isfinite(t.specular[c])) return false;
  return true;
}

// h = normalize(l + e) is zero only for a light exactly behind the point as the eye sees it (l =
// -e), and shade() computes h only when n·l > 0, so the normal must face away from the eye (n·e <
// 0): an interpolated normal just past a smooth mesh's silhouette. There l + e is exactly zero, and
// only the guard in safeNormalize keeps 0/0 out of n·h (Blinn-Phong's specular would be NaN without
// it).
TEST(ShadingTest, HalfVectorOfZeroLengthGivesNoNaN) {
  for (Model m : {Model::Phong, Model::BlinnPhong, Model::Toon}) {
    Surface s = facing(m);  // p = (0, 0, -2): e = (0, 0, 1)
    s.n = dvec3(0, 0, -1);  // facing away from the eye, toward the light behind p
    const Incident behind{dvec3(0, 0, -1), dvec3(1.0)};
    ASSERT_EQ(behind.l + safeNormalize(-s.p),
              dvec3(0.0));                    // the half vector's input is exactly zero
    ASSERT_GT(glm::dot(s.n, behind.l), 0.0);  // and shade() gets as far as computing it
    const Terms t = shade(s, behind);
    EXPECT_TRUE(finite(t)) << static_cast<int>(m);
    EXPECT_EQ(t.diffuse, s.kd);  // n·l = 1 (toon: ceil(4)/4 = 1)
    // no half vector, no reflection toward the eye
    EXPECT_EQ(t.specular, dvec3(0.0)) << static_cast<int>(m);
    // A hair off l = -e, |l + e| = 1e-9 is under the guard's floor (1e-6): still finite, still no
    // highlight.
    const Incident nearly{glm::normalize(dvec3(1e-9, 0, -1)), dvec3(1.0)};
    const Terms u = shade(s, nearly);
    EXPECT_TRUE(finite(u)) << static_cast<int>(m);
    EXPECT_NEAR(u.specular.x, 0.0, 1e-12) << static_cast<int>(m);
  }
  // pbr there: h = 0 gives v·h = n·h = 0, so F = 1 and D = alpha^2/pi, all finite.
  Surface s = facing(Model::Pbr);
  s.n = dvec3(0, 0, -1);
  EXPECT_TRUE(finite(shade(s, {dvec3(0, 0, -1), dvec3(1.0)})));
  EXPECT_EQ(safeNormalize(dvec3(0.0)), dvec3(0.0));
}

}  // namespace
}  // namespace illum::reference
