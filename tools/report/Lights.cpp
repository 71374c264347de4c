// Exercises 5 and 6 (light types, many lights and a sun) and the normal-matrix picture.
#include "Sections.hpp"

#include "scene/SceneFile.hpp"
#include "scene/Shapes.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <random>

namespace illum::report {

namespace {

Material matte() {
  Material m;
  m.model = ShadingModel::Phong;  // a course material names its model
  m.kd = glm::vec3(0.8f);
  m.ks = glm::vec3(0.25f);
  m.shininess = 16.0f;
  return m;
}

// A square tilted 70 degrees back from the camera, so the light's footprint shows.
Scene tiltedPlane(Light light) {
  Scene scene = shapeScene(makePlane(1, 0), matte(), 4.0f, 0.9f);
  scene.instances[0].world = glm::rotate(glm::mat4(1.0f), glm::radians(70.0f), glm::vec3(1, 0, 0)) *
                             glm::scale(glm::mat4(1.0f), glm::vec3(2.5f));
  scene.lights.push_back(std::move(light));
  return scene;
}

SpotLight spotAt(glm::vec3 position, glm::vec3 target, float inner, float outer, float exponent) {
  SpotLight s;
  s.position = position;
  s.direction = glm::normalize(target - position);
  s.innerCone = inner;
  s.outerCone = outer;
  s.exponent = exponent;
  s.intensity = 3.0f;
  return s;
}

}  // namespace

void lightTypes(Gallery& g) {
  g.text
      << "## 5. Point, directional and spot lights\n\n"
      << "The same tilted plane under each light. The course's spot (a cut-off angle and an exponent) is a KHR "
         "spot with inner = outer = cut-off and `extras.illum.spotExponent`; KHR's own spot fades smoothly from "
         "the inner to the outer cone.\n\n";
  DirectionalLight sun;
  sun.direction = glm::normalize(glm::vec3(-0.4f, -0.5f, -1.0f));
  const glm::vec3 above(0.0f, 0.4f, 2.2f);
  const auto frameOf = frame(RenderPath::Deferred);
  g.images(
      {{"point", g.shot("light_point", tiltedPlane(pointLight(above, 2.0f)), frameOf).link},
       {"directional", g.shot("light_directional", tiltedPlane({"sun", sun}), frameOf).link},
       {"spot: cut-off 0.35 rad, exponent 8",
        g.shot("light_spot_seed",
               tiltedPlane({"seed spot", spotAt(above, {0, 0, 0}, 0.35f, 0.35f, 8.0f)}), frameOf)
            .link},
       {"spot: KHR inner 0.2, outer 0.45",
        g.shot("light_spot_khr",
               tiltedPlane({"KHR spot", spotAt(above, {0, 0, 0}, 0.2f, 0.45f, 0.0f)}), frameOf)
            .link}});
}

void manyLightsAndSun(Gallery& g, const std::filesystem::path& sunScene) {
  Scene scene;
  scene.source = "(report: many lights)";
  Material floor = matte(), ball = plastic(48.0f);
  ball.kd = glm::vec3(0.7f);
  scene.materials = {floor, ball};
  scene.meshes.push_back({"floor", {makePlane(1, 0)}});
  scene.meshes.push_back({"ball", {makeSphere(24, 48, 1)}});
  scene.instances.push_back({0, glm::scale(glm::mat4(1.0f), glm::vec3(6.0f))});
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      scene.instances.push_back(
          {1, glm::translate(glm::mat4(1.0f), glm::vec3(-4.0f + 2.0f * i, 0.5f, -4.0f + 2.0f * j)) *
                  glm::scale(glm::mat4(1.0f), glm::vec3(0.5f))});
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  constexpr int kLights = 256;
  for (int i = 0; i < kLights; ++i) {
    PointLight p;
    p.position = {-6.0f + 12.0f * u(rng), 0.2f + 0.8f * u(rng), -6.0f + 12.0f * u(rng)};
    p.color = glm::vec3(u(rng), u(rng), u(rng));
    p.color /= std::max({p.color.r, p.color.g, p.color.b});
    p.intensity = 0.25f;
    p.range = 1.4f;
    scene.lights.push_back({"party", p});
  }
  Camera camera;
  camera.world =
      glm::inverse(glm::lookAt(glm::vec3(0.0f, 7.0f, 9.0f), glm::vec3(0.0f), glm::vec3(0, 1, 0)));
  camera.znear = 0.5f;
  camera.zfar = 50.0f;
  scene.camera = camera;
  scene.ambient = glm::vec3(0.01f);

  g.text
      << "## 6. Many lights, and a sun\n\n"
      << fmt::format(
             "{} coloured point lights (range 1.4) over a floor and 25 spheres, by the deferred path "
             "with light volumes (`--lighting volumes`; `auto` picks tiles for this many): each light is "
             "an instanced sphere volume that shades only the pixels it covers, as the light-count view "
             "shows.\n\n",
             kLights);
  const auto volumes = [](View view) {
    RenderSettings s = frame(RenderPath::Deferred, view);
    s.lighting = Lighting::Volumes;
    return s;
  };
  g.images({{"final", g.shot("many_lights", scene, volumes(View::Final)).link},
            {"light-count", g.shot("many_lights_count", scene, volumes(View::LightCount)).link}});
  RenderSettings timing = volumes(View::Final);
  timing.width = timing.height = 512;
  const double deferred = Gallery::medianMs(scene, timing, 3);
  timing.path = RenderPath::Forward;
  const double forward = Gallery::medianMs(scene, timing, 3);
  timing.path = RenderPath::Gouraud;
  const double gouraud = Gallery::medianMs(scene, timing, 3);
  g.text
      << "| path | frame at 512x512 (median of 3, ms) |\n|---|---:|\n"
      << fmt::format(
             "| deferred (light volumes) | {:.1f} |\n| forward per-pixel (every light at every pixel) | {:.1f} |\n"
             "| Gouraud (every light at every vertex) | {:.1f} |\n\n",
             deferred, forward, gouraud)
      << "**How to handle many lights** (the course's question 6.5): one storage buffer holds them all, so "
         "there is no cap short of memory and no shader recompile when their number changes; the deferred path "
         "shades each light only where its volume reaches, so the cost follows the pixel-light pairs, not "
         "lights x pixels.\n\n"
      << "**The sun** (`samples/sun.scene.json`, a day of 20 s): a directional light turning about a tilted "
         "axis, warm and dim near the horizon, gone below it, while the ambient and the sky follow; at night "
         "the street lamps (spots) take over.\n\n";
  Scene day = loadScene(sunScene);
  std::vector<std::pair<std::string, std::string>> times;
  for (const float t : {0.6f, 2.0f, 5.0f, 8.5f, 12.0f}) {
    animate(day, t);
    const auto state = day.animation.sun->at(t);
    times.push_back(
        {fmt::format("t = {} s, sun at {:.0f} deg", t, glm::degrees(std::asin(state.elevation))),
         g.shot(fmt::format("sun_{:04.1f}", t), day, frame(RenderPath::Deferred)).link});
  }
  g.images(times);
}

void normalMatrix(Gallery& g) {
  Scene scene = sphere(48, plastic(32.0f));
  scene.instances[0].world = glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 0.4f, 1.0f));
  RenderSettings right = frame(RenderPath::Forward), wrong = right;
  wrong.modelViewNormals = true;
  g.text
      << "## The normal matrix\n\n"
      << "The sphere squashed to 40% of its height. Normals through `transpose(inverse(mat3(modelView)))` stay "
         "perpendicular to the surface; through the model-view matrix itself they are squashed too, tilt toward "
         "the equator's plane, and the lighting no longer fits the shape.\n\n";
  g.images({{"normal matrix (right)", g.shot("normals_right", scene, right).link},
            {"model-view matrix (wrong)", g.shot("normals_wrong", scene, wrong).link}});
}

}  // namespace illum::report
