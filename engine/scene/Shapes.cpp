#include "scene/Shapes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace illum {

namespace {
Primitive finish(Primitive p) {
  p.hasTexcoords = true;
  for (const auto& v : p.vertices) p.bounds.add(v.position);
  return p;
}

// A (columns+1) x (rows+1) grid of vertices from `at(u, v)`, two triangles per cell.
template <class F>
void grid(Primitive& p, int columns, int rows, F at) {
  const auto base = static_cast<std::uint32_t>(p.vertices.size());
  for (int r = 0; r <= rows; ++r)
    for (int c = 0; c <= columns; ++c)
      p.vertices.push_back(at(static_cast<float>(c) / columns, static_cast<float>(r) / rows));
  const auto stride = static_cast<std::uint32_t>(columns + 1);
  for (std::uint32_t r = 0; r < static_cast<std::uint32_t>(rows); ++r)
    for (std::uint32_t c = 0; c < static_cast<std::uint32_t>(columns); ++c) {
      const std::uint32_t a = base + r * stride + c, b = a + stride;
      p.indices.insert(p.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
}
}  // namespace

Primitive makeSphere(int rings, int segments, int material) {
  Primitive p;
  p.material = material;
  rings = std::max(rings, 2);
  segments = std::max(segments, 3);
  grid(p, segments, rings, [](float u, float v) {
    const float theta = std::numbers::pi_v<float> * v, phi = 2.0f * std::numbers::pi_v<float> * u;
    const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                      -std::sin(theta) * std::sin(phi));
    return Vertex{n, n, {u, v}};
  });
  // Drop the zero-area triangles at the poles: cell (r, c) emitted triangles 2 (r * segments + c)
  // and +1; in the first row the first of them joins two pole vertices, in the last row the second
  // does.
  std::vector<std::uint32_t> kept;
  for (std::size_t t = 0; t < p.indices.size() / 3; ++t) {
    const std::size_t row = t / 2 / static_cast<std::size_t>(segments);
    const bool pole =
        (row == 0 && t % 2 == 0) || (row == static_cast<std::size_t>(rings - 1) && t % 2 == 1);
    if (!pole)
      kept.insert(kept.end(), p.indices.begin() + static_cast<std::ptrdiff_t>(3 * t),
                  p.indices.begin() + static_cast<std::ptrdiff_t>(3 * t + 3));
  }
  p.indices = std::move(kept);
  return finish(std::move(p));
}

Primitive makePlane(int divisions, int material) {
  Primitive p;
  p.material = material;
  divisions = std::max(divisions, 1);
  grid(p, divisions, divisions, [](float u, float v) {
    return Vertex{{2.0f * u - 1.0f, 0.0f, 2.0f * v - 1.0f}, {0.0f, 1.0f, 0.0f}, {u, v}};
  });
  return finish(std::move(p));
}

Scene shapeScene(Primitive shape, const Material& material, float distance, float yfov) {
  Scene scene;
  scene.source = "(generated shape)";
  shape.material = 0;
  scene.meshes.push_back({"shape", {std::move(shape)}});
  scene.instances.push_back({0, glm::mat4(1.0f)});
  scene.materials.push_back(material);
  Camera camera;
  camera.world[3] = glm::vec4(0.0f, 0.0f, distance, 1.0f);
  camera.yfov = yfov;
  camera.znear = distance * 0.05f;
  camera.zfar = distance * 10.0f;
  scene.camera = camera;
  return scene;
}

Primitive makeBox(int material) {
  Primitive p;
  p.material = material;
  for (int axis = 0; axis < 3; ++axis)
    for (const float sign : {-1.0f, 1.0f}) {
      glm::vec3 n(0.0f);
      n[axis] = sign;
      // grid() winds (0,0) -> (0,1) -> (1,0): counter-clockwise from outside when v x u = n.
      glm::vec3 u(0.0f), v(0.0f);
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = 1.0f;
      if (sign > 0) std::swap(u, v);
      grid(p, 1, 1, [&](float a, float b) {
        return Vertex{n + (2.0f * a - 1.0f) * u + (2.0f * b - 1.0f) * v, n, {a, b}};
      });
    }
  return finish(std::move(p));
}

}  // namespace illum
