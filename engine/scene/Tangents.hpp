#pragma once
#include "scene/Scene.hpp"

namespace illum {

// Tangents for a primitive that has texture coordinates but no TANGENT (docs/lighting.md, "Normal
// maps"): per vertex, the sum of its triangles' UV-derived tangents (each along increasing u,
// weighted by the triangle's area in UV space), made orthogonal to the normal; w is the sign that
// turns cross(n, t) into the direction of decreasing v, the map's +Y (glTF's v runs down the
// image). MikkTSpace in spirit: it also splits no vertices, but it does not weight by corner angle.
// A vertex whose triangles all have degenerate UVs gets a tangent orthogonal to its normal.
// `uvSet`: the TEXCOORD the normal map reads (0, or 1: Primitive::texcoords1).
void generateTangents(Primitive& primitive, int uvSet = 0);

}  // namespace illum
