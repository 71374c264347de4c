#include "support/Scenes.hpp"

#include "scene/Shapes.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace illum::test {

// A course material: it names its model, as the course's scenes do (one that names none is glTF's).
Material shinyMaterial() {
  Material m;
  m.model = ShadingModel::Phong;
  m.kd = glm::vec3(0.6f, 0.5f, 0.4f);
  m.ks = glm::vec3(0.5f);
  m.shininess = 24.0f;
  m.metallic = 0.5f;  // pbr's: half metal, a highlight neither sharp nor flat
  m.roughness = 0.35f;
  return m;
}

Material glowingMaterial() {
  Material m = shinyMaterial();
  m.emissive = {0.01f, 0.0f, 0.02f};
  return m;
}

Scene facingPlane(const Material& material, float distance, float halfSize) {
  Scene scene;
  scene.source = "(analytic plane)";
  const float h = halfSize > 0.0f ? halfSize : 50.0f * distance;
  Primitive p;
  const glm::vec3 n(0, 0, 1);
  p.vertices = {{{-h, -h, -distance}, n, {0, 0}},
                {{h, -h, -distance}, n, {1, 0}},
                {{h, h, -distance}, n, {1, 1}},
                {{-h, h, -distance}, n, {0, 1}}};
  p.indices = {0, 1, 2, 0, 2, 3};
  p.material = 0;
  for (const auto& v : p.vertices) p.bounds.add(v.position);
  scene.meshes.push_back({"plane", {p}});
  scene.instances.push_back({0, glm::mat4(1.0f)});
  scene.materials.push_back(material);
  Camera camera;
  camera.yfov = 0.9f;
  camera.znear = 0.05f;
  camera.zfar = 100.0f * distance;
  scene.camera = camera;
  return scene;
}

PointLight pointLight(glm::vec3 position, float intensity, std::optional<float> range) {
  PointLight p;
  p.position = position;
  p.intensity = intensity;
  p.range = range;
  return p;
}

DirectionalLight directionalLight(glm::vec3 direction, float intensity) {
  DirectionalLight d;
  d.direction = direction;
  d.intensity = intensity;
  return d;
}

SpotLight spotLight(float inner, float outer, float exponent, float intensity, float range) {
  SpotLight s;
  s.position = {0.0f, 0.0f, -1.0f};
  s.direction = glm::normalize(glm::vec3(0.2f, 0.1f, -1.0f));
  s.innerCone = inner;
  s.outerCone = outer;
  s.exponent = exponent;
  s.intensity = intensity;
  s.range = range;
  return s;
}

Light standardLight(int type) {
  if (type == LIGHT_POINT) {
    PointLight p = pointLight({0.8f, 0.5f, -2.5f}, 3.0f);
    p.color = {1.0f, 0.9f, 0.8f};
    return {"point", p};
  }
  if (type == LIGHT_SPOT) {
    SpotLight s = spotLight(0.2f, 0.45f, 2.0f, 8.0f, 6.0f);
    s.direction = glm::normalize(glm::vec3(0.3f, 0.2f, -3.0f));
    return {"spot", s};
  }
  return {"directional", directionalLight(glm::normalize(glm::vec3(-0.3f, -0.4f, -1.0f)), 1.2f)};
}

Scene litPlane(const Material& material) {
  Scene scene = facingPlane(material, kPlaneDistance);
  scene.lights.push_back(standardLight(LIGHT_POINT));
  return scene;
}

Scene polesBeforeAWall() {
  Scene scene = facingPlane(shinyMaterial(), 20.0f, 30.0f);
  scene.source = "(poles before a wall)";
  const int box = static_cast<int>(scene.meshes.size());
  scene.meshes.push_back({"pole", {makeBox(0)}});
  for (int i = 0; i < 20; ++i) {
    const float x = -4.0f + 0.4f * static_cast<float>(i), z = -3.0f - 0.15f * static_cast<float>(i);
    scene.instances.push_back(
        {box, glm::scale(glm::translate(glm::mat4(1.0f), {x, 0.0f, z}), {0.03f, 4.0f, 0.03f})});
  }
  // Half the lights among the poles (short reach), half just before the wall.
  for (int i = 0; i < 96; ++i) {
    const float t = static_cast<float>(i / 2), wall = static_cast<float>(i % 2);
    const glm::vec3 p(-4.5f + 0.19f * t, 1.5f * std::sin(t * 0.7f),
                      wall > 0.0f ? -19.0f + 0.5f * std::sin(t) : -3.0f - 0.07f * t);
    const float range = wall > 0.0f ? 2.5f + 0.02f * t : 0.6f + 0.02f * t;
    if (i % 4 == 3) {
      SpotLight s = spotLight(0.3f, 0.7f, 2.0f, 2.0f, range);
      s.position = p;
      s.direction = glm::normalize(glm::vec3(0.3f * std::sin(t), 0.3f * std::cos(t), -1.0f));
      scene.lights.push_back({"spot", s});
    } else {
      scene.lights.push_back({"point", pointLight(p, 0.5f, range)});
    }
  }
  return scene;
}

}  // namespace illum::test
