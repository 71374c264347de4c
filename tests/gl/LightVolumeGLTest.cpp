// Light volumes: they must never cut light off (every pixel the reference lights is shaded), must
// stay right with the camera inside them, and must bound the work to the pixels they cover.
#include "render/Renderer.hpp"
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/ImageCompare.hpp"
#include "support/Scenes.hpp"

namespace illum::test {
namespace {

RenderSettings small() { return exactSettings(128, 96); }

Material plain() {
  Material m;
  m.kd = glm::vec3(0.7f);
  m.ks = glm::vec3(0.3f);
  m.shininess = 16.0f;
  return m;
}

struct Coverage {
  int shaded = 0;  // pixels the light-count view counts
  int lit = 0;     // pixels the reference gets light at
  int missed = 0;  // lit but not shaded: light cut off by the volume
};

Coverage coverage(const Scene& scene, RenderSettings settings) {
  settings.view = View::LightCount;
  const HdrImage counts = renderHdr(scene, settings);
  Scene unlit = scene;
  unlit.lights.clear();
  const HdrImage withLight = referenceImage(scene, settings, kPlaneDistance);
  const HdrImage ambientOnly = referenceImage(unlit, settings, kPlaneDistance);
  Coverage c;
  for (int y = 0; y < settings.height; ++y)
    for (int x = 0; x < settings.width; ++x) {
      const bool shaded = counts.at(x, y)[0] > 0.5f;
      const bool lit = withLight.at(x, y)[0] > ambientOnly.at(x, y)[0];
      c.shaded += shaded;
      c.lit += lit;
      c.missed += lit && !shaded;
    }
  return c;
}

class LightVolumeGLTest : public GLTest {};

TEST_F(LightVolumeGLTest, PointVolumeCoversItsLightAndLittleElse) {
  Scene scene = facingPlane(plain(), kPlaneDistance);
  scene.lights.push_back({"small point", pointLight({0.4f, -0.2f, -3.6f}, 1.0f, 0.9f)});
  const Coverage c = coverage(scene, small());
  EXPECT_GT(c.lit, 100);
  EXPECT_EQ(c.missed, 0);
  // The sphere's silhouette exceeds the lit disc on the plane, but a fullscreen draw would shade
  // 12288.
  EXPECT_LT(c.shaded, 4 * c.lit);
}

TEST_F(LightVolumeGLTest, SpotConeCoversItsLightAndLittleElse) {
  Scene scene = facingPlane(plain(), kPlaneDistance);
  scene.lights.push_back({"narrow spot", spotLight(0.05f, 0.15f, 0.0f, 5.0f, 4.0f)});
  const Coverage c = coverage(scene, small());
  EXPECT_GT(c.lit, 50);
  EXPECT_EQ(c.missed, 0);
  EXPECT_LT(c.shaded, 4 * c.lit);
}

TEST_F(LightVolumeGLTest, CameraInsideAVolumeIsStillLitCorrectly) {
  Scene scene = facingPlane(plain(), kPlaneDistance);
  // The camera (at the origin) is well inside the range.
  scene.lights.push_back({"surrounding point", pointLight({0.0f, 0.0f, -0.5f}, 6.0f, 30.0f)});
  const RelativeError e = relativeError(renderHdr(scene, small()),
                                        referenceImage(scene, small(), kPlaneDistance), 1e-3);
  EXPECT_LE(e.worst, 2.5e-3) << "at " << e.x << "," << e.y << " gl " << e.gl << " ref " << e.ref;
}

TEST_F(LightVolumeGLTest, SmallerCutoffGrowsTheVolume) {
  Scene scene = facingPlane(plain(), kPlaneDistance);
  scene.lights.push_back(
      {"unbounded point",
       pointLight({0.0f, 0.0f, -3.5f}, 0.02f)});  // no range: the cutoff decides it
  RenderSettings coarse = small(), fine = small();
  coarse.cutoff = 1.0f / 16.0f;
  fine.cutoff = 1.0f / 4096.0f;
  const Coverage a = coverage(scene, coarse), b = coverage(scene, fine);
  EXPECT_EQ(a.missed, 0);
  EXPECT_EQ(b.missed, 0);
  EXPECT_GT(b.shaded, 4 * a.shaded);
}

}  // namespace
}  // namespace illum::test
