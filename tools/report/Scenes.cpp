#include "Sections.hpp"

#include "scene/Shapes.hpp"

namespace illum::report {

Material plastic(float shininess) {
  Material m;
  m.name = "red plastic";
  m.model = ShadingModel::Phong;  // a course material names its model
  m.metallic = 0.0f;              // pbr's view of it: a dielectric, about as glossy
  m.roughness = 0.3f;
  m.kd = glm::vec3(0.75f, 0.18f, 0.12f);
  m.ks = glm::vec3(0.6f);
  m.shininess = shininess;
  return m;
}

Light pointLight(glm::vec3 position, float intensity, glm::vec3 color) {
  PointLight p;
  p.position = position;
  p.intensity = intensity;
  p.color = color;
  return {"point", p};
}

Scene sphere(int rings, const Material& material) {
  Scene scene = shapeScene(makeSphere(rings, 2 * rings, 0), material, 4.2f);
  scene.lights.push_back(pointLight({2.0f, 2.0f, 3.0f}, 10.0f));
  return scene;
}

RenderSettings frame(RenderPath path, View view) {
  RenderSettings s;
  s.width = 256;
  s.height = 256;
  s.path = path;
  s.view = view;
  return s;
}

}  // namespace illum::report
