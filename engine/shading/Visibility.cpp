#include "shading/Visibility.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <limits>

namespace illum::reference {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Möller and Trumbore's ray-triangle test, both sides: the distance along the ray and the
// barycentrics (u, v) of the hit, or nothing.
struct Crossing {
  double t, u, v;
};
std::optional<Crossing> cross(const dvec3& o, const dvec3& d, const dvec3& a, const dvec3& e1,
                              const dvec3& e2) {
  const dvec3 p = glm::cross(d, e2);
  const double det = glm::dot(e1, p);
  if (std::abs(det) < 1e-300) return std::nullopt;
  const double inv = 1.0 / det;
  const dvec3 s = o - a;
  const double u = glm::dot(s, p) * inv;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  const dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(d, q) * inv;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  return Crossing{glm::dot(e2, q) * inv, u, v};
}

// The slab test: the ray's entry into the box, if it enters before tMax.
bool enters(const dvec3& o, const dvec3& inverse, const dvec3& min, const dvec3& max, double tMax) {
  double t0 = 0.0, t1 = tMax;
  for (int i = 0; i < 3; ++i) {
    double a = (min[i] - o[i]) * inverse[i], b = (max[i] - o[i]) * inverse[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, std::isnan(a) ? t0 : a);
    t1 = std::min(t1, std::isnan(b) ? t1 : b);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

SceneRays::SceneRays(const Scene& scene) : scene_(scene) {
  for (const auto& instance : scene.instances) {
    const glm::dmat4 world(instance.world);
    for (const auto& p : scene.meshes[static_cast<std::size_t>(instance.mesh)].primitives) {
      const bool caster = scene.material(p.material).alphaMode != AlphaMode::Blend;
      for (std::size_t i = 0; i + 2 < p.indices.size(); i += 3) {
        dvec3 v[3];
        glm::vec2 uv[3];
        for (int k = 0; k < 3; ++k) {
          const Vertex& vertex = p.vertices[p.indices[i + static_cast<std::size_t>(k)]];
          v[k] = dvec3(world * glm::dvec4(glm::dvec3(vertex.position), 1.0));
          uv[k] = vertex.texcoord;
        }
        triangles_.push_back(
            {v[0], v[1] - v[0], v[2] - v[0], {uv[0], uv[1], uv[2]}, p.material, caster});
      }
    }
  }
  if (!triangles_.empty()) build(0, static_cast<int>(triangles_.size()));
}

// Median split on the longest axis of the centroids, down to leaves of 4.
int SceneRays::build(int first, int count) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back({dvec3(kInfinity), dvec3(-kInfinity), first, count, 0});
  dvec3 lo(kInfinity), hi(-kInfinity);
  for (int i = first; i < first + count; ++i) {
    const Triangle& t = triangles_[static_cast<std::size_t>(i)];
    for (const dvec3& v : {t.a, t.a + t.e1, t.a + t.e2}) {
      nodes_[static_cast<std::size_t>(index)].min =
          glm::min(nodes_[static_cast<std::size_t>(index)].min, v);
      nodes_[static_cast<std::size_t>(index)].max =
          glm::max(nodes_[static_cast<std::size_t>(index)].max, v);
    }
    const dvec3 c = t.a + (t.e1 + t.e2) / 3.0;
    lo = glm::min(lo, c);
    hi = glm::max(hi, c);
  }
  if (count <= 4) return index;
  const dvec3 extent = hi - lo;
  const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
  const auto begin = triangles_.begin() + first;
  std::nth_element(begin, begin + count / 2, begin + count,
                   [axis](const Triangle& a, const Triangle& b) {
                     return (a.a + (a.e1 + a.e2) / 3.0)[axis] < (b.a + (b.e1 + b.e2) / 3.0)[axis];
                   });
  build(first, count / 2);  // at index + 1
  const int right = build(first + count / 2, count - count / 2);
  nodes_[static_cast<std::size_t>(index)].count = 0;
  nodes_[static_cast<std::size_t>(index)].right = right;
  return index;
}

template <class Visit>
void SceneRays::traverse(const dvec3& origin, const dvec3& direction, double tMax,
                         Visit visit) const {
  if (nodes_.empty()) return;
  const dvec3 inverse = 1.0 / direction;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (!enters(origin, inverse, node.min, node.max, tMax)) continue;
    if (node.count == 0) {
      stack[top++] = node.right;
      stack[top++] = static_cast<int>(&node - nodes_.data()) + 1;
      continue;
    }
    for (int i = node.first; i < node.first + node.count; ++i)
      if (!visit(triangles_[static_cast<std::size_t>(i)])) return;
  }
}

bool SceneRays::kept(const Triangle& t, double u, double v) const {
  const Material& m = scene_.material(t.material);
  if (m.alphaMode != AlphaMode::Mask) return true;
  double alpha = m.baseColor.a;
  const TextureSlot& slot = m.baseColorTexture;
  if (slot.used() && slot.texCoord == 0) {
    const TextureImage& image = scene_.textures[static_cast<std::size_t>(slot.texture)];
    if (image.rgba && image.width > 0 && image.height > 0) {
      const glm::vec2 uv0 = t.uv[0] * static_cast<float>(1.0 - u - v) +
                            t.uv[1] * static_cast<float>(u) + t.uv[2] * static_cast<float>(v);
      const glm::vec2 uv = glm::vec2(slot.uvTransform * glm::vec3(uv0, 1.0f));
      // The texel under the hit, repeating (glTF's default wrap).
      const auto wrap = [](float x, int n) {
        const int i = static_cast<int>(std::floor(x * static_cast<float>(n)));
        return ((i % n) + n) % n;
      };
      const auto texel = static_cast<std::size_t>(wrap(uv.y, image.height) * image.width +
                                                  wrap(uv.x, image.width));
      alpha *= (*image.rgba)[texel * 4 + 3] / 255.0;
    }
  }
  return alpha >= m.alphaCutoff;
}

std::optional<SceneRays::Hit> SceneRays::nearest(const dvec3& origin,
                                                 const dvec3& direction) const {
  std::optional<Hit> best;
  double tMax = kInfinity;
  traverse(origin, direction, tMax, [&](const Triangle& t) {
    if (const auto c = cross(origin, direction, t.a, t.e1, t.e2);
        c && c->t > 0.0 && c->t < tMax && kept(t, c->u, c->v)) {
      tMax = c->t;
      best =
          Hit{c->t, origin + direction * c->t, glm::normalize(glm::cross(t.e1, t.e2)), t.material};
    }
    return true;
  });
  return best;
}

bool SceneRays::blocked(const dvec3& origin, const dvec3& direction, double tMin,
                        double tMax) const {
  bool hit = false;
  traverse(origin, direction, tMax, [&](const Triangle& t) {
    if (!t.caster) return true;
    const auto c = cross(origin, direction, t.a, t.e1, t.e2);
    hit = c && c->t > tMin && c->t < tMax && kept(t, c->u, c->v);
    return !hit;
  });
  return hit;
}

double SceneRays::visibility(const Light& light, const dvec3& p) const {
  if (!light.castShadows) return 1.0;
  const double eps = 1e-4 * std::max(1.0, glm::length(p));
  if (const auto* d = std::get_if<DirectionalLight>(&light.kind))
    return blocked(p, -glm::normalize(dvec3(d->direction)), eps, kInfinity) ? 0.0 : 1.0;
  const dvec3 position = std::visit(
      [](const auto& l) {
        if constexpr (requires { l.position; })
          return dvec3(l.position);
        else
          return dvec3(0.0);
      },
      light.kind);
  const double distance = glm::length(position - p);
  return blocked(p, (position - p) / distance, eps, distance - eps) ? 0.0 : 1.0;
}

}  // namespace illum::reference
