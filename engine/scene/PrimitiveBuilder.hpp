#pragma once
#include "scene/Scene.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace illum {

// Raw attributes of one glTF primitive, as read from its accessors.
struct PrimitiveInput {
  std::vector<float> positions;        // xyz per vertex
  std::vector<float> normals;          // xyz per vertex, or empty
  std::vector<float> texcoords;        // uv per vertex, or empty
  std::vector<float> texcoords1;       // TEXCOORD_1, uv per vertex, or empty
  std::vector<float> colors;           // rgba per vertex, or empty
  std::vector<float> tangents;         // xyzw per vertex, or empty
  std::vector<std::uint32_t> indices;  // empty: non-indexed
  int mode = 4;                        // glTF primitive mode
  // JOINTS_n and WEIGHTS_n, four per vertex, for each set given (the second only with the first)
  std::vector<std::vector<float>> joints, weights;
  struct Target {
    std::vector<float> positions, normals, tangents;  // xyz deltas per vertex, or empty
  };
  std::vector<Target> targets;
};

struct BuildReport {
  std::size_t droppedTriangles = 0;  // out-of-range indices or non-finite positions
  std::size_t repairedNormals = 0;   // zero-length or non-finite normals replaced by face normals
  std::size_t unweighted = 0;        // skinned vertices whose weights sum to 0: left unskinned
};

// Turns triangles, strips and fans into an indexed triangle list; generates flat normals when the
// input has none (glTF rule), normalises given normals, repairs unusable ones, drops broken
// triangles; skin weights are divided by their sum (a non-finite or negative one counts as 0);
// colours are clamped to [0, 1] and a non-finite colour or tangent component becomes 1
// and 0. Returns false (with nothing built) for point and line modes, which the engine does not
// draw.
bool buildPrimitive(const PrimitiveInput& in, Primitive& out, BuildReport& report);

// The triangle list of a triangle-like mode: TRIANGLES as is, strips and fans unrolled (glTF
// 3.7.2.1).
std::vector<std::uint32_t> triangulate(const std::vector<std::uint32_t>& order, int mode);

}  // namespace illum
