#pragma once
// Exact visibility (docs/lighting.md, "Shadows"), in double precision: the reference that shadow
// maps are measured against. A light's V at p is 0 where the segment from p toward the light meets
// an opaque triangle (OPAQUE, or MASK where its texel is kept), 1 elsewhere; BLEND triangles cast
// none. Triangles are found through a bounding-volume hierarchy, so a frame's worth of rays over a
// sample scene takes seconds, not hours.
#include "scene/Scene.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

namespace illum::reference {

using glm::dvec3;

class SceneRays {
public:
  explicit SceneRays(const Scene& scene);

  struct Hit {
    double t;
    dvec3 p;  // world
    dvec3 n;  // the triangle's unit normal (either side)
    int material;
  };
  // The nearest triangle along the ray, casters and blended ones alike (what a camera sees).
  std::optional<Hit> nearest(const dvec3& origin, const dvec3& direction) const;
  // Whether a caster meets the ray at a distance t with tMin < t < tMax (direction unit).
  bool blocked(const dvec3& origin, const dvec3& direction, double tMin, double tMax) const;

  // V of `light` at world point p (1 for a light that casts none), with the light's range as
  // `cutoff` makes it.
  double visibility(const Light& light, const dvec3& p) const;

private:
  struct Triangle {
    dvec3 a, e1, e2;  // a vertex and the two edges from it
    glm::vec2 uv[3];
    int material;
    bool caster;
  };
  struct Node {
    dvec3 min, max;
    int first, count;  // a leaf's triangles [first, first + count); an inner node has count 0
    int right;         // an inner node's second child (its first is the next node)
  };
  template <class Visit>
  void traverse(const dvec3& origin, const dvec3& direction, double tMax, Visit visit) const;
  bool kept(const Triangle& t, double u, double v) const;  // MASK: the texel's alpha passes
  int build(int first, int count);

  const Scene& scene_;
  std::vector<Triangle> triangles_;
  std::vector<Node> nodes_;
};

}  // namespace illum::reference
