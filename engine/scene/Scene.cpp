#include "scene/Scene.hpp"

#include <glm/matrix.hpp>

namespace illum {

bool MeshInstance::mirrored() const { return glm::determinant(glm::mat3(world)) < 0.0f; }

Bounds MeshInstance::bounds(const Mesh& of) const {
  if (pose) return pose->bounds;
  Bounds b;
  for (const auto& primitive : of.primitives) b.add(primitive.bounds);
  return b;
}

Bounds Scene::bounds() const {
  Bounds b;
  for (const auto& instance : instances)
    b.add(instance.bounds(meshes[static_cast<std::size_t>(instance.mesh)])
              .transformed(instance.world));
  return b;
}

std::size_t Scene::triangleCount() const {
  std::size_t n = 0;
  for (const auto& instance : instances)
    for (const auto& primitive : meshes[instance.mesh].primitives) n += primitive.triangleCount();
  return n;
}

const Material& Scene::material(int index) const {
  static const Material defaultMaterial = [] {
    Material m;
    m.name = "(default)";
    return m;
  }();
  return index >= 0 && index < static_cast<int>(materials.size()) ? materials[index]
                                                                  : defaultMaterial;
}

}  // namespace illum
