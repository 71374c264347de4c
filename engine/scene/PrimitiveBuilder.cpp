#include "scene/PrimitiveBuilder.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <numeric>

namespace illum {

namespace {

constexpr int kTriangles = 4, kStrip = 5, kFan = 6;

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

glm::vec3 faceNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  return glm::cross(b - a, c - a);  // counter-clockwise front side, length = twice the area
}

// N components per vertex of `values` (empty: none), in the output's vertex order.
template <int N, typename Repair>
std::vector<glm::vec<N, float>> gather(const std::vector<float>& values,
                                       const std::vector<std::uint32_t>& source, Repair repair) {
  std::vector<glm::vec<N, float>> out;
  if (values.empty()) return out;
  out.reserve(source.size());
  for (const std::uint32_t i : source) {
    glm::vec<N, float> v;
    for (int c = 0; c < N; ++c) v[c] = repair(values[N * i + c]);
    out.push_back(v);
  }
  return out;
}

// Joints and weights per output vertex, vertex-major, with each vertex's weights summing to 1, and
// the bounds of the vertices each joint moves.
void gatherSkin(const PrimitiveInput& in, const std::vector<std::uint32_t>& source, Primitive& out,
                BuildReport& report) {
  const auto sets = in.joints.size();
  out.influenceSets = static_cast<int>(sets);
  for (std::size_t v = 0; v < source.size(); ++v) {
    float sum = 0.0f;
    glm::uvec4 joints[2];
    glm::vec4 weights[2];
    for (std::size_t s = 0; s < sets; ++s)
      for (int c = 0; c < 4; ++c) {
        const float w = in.weights[s][4 * source[v] + c];
        weights[s][c] = std::isfinite(w) && w > 0.0f ? w : 0.0f;
        joints[s][c] = static_cast<std::uint32_t>(in.joints[s][4 * source[v] + c]);
        sum += weights[s][c];
      }
    // (a sum under FLT_MIN would divide into infinities: no weight at all)
    const bool weighted = sum >= std::numeric_limits<float>::min() && std::isfinite(sum);
    if (!weighted) ++report.unweighted;
    for (std::size_t s = 0; s < sets; ++s) {
      const glm::vec4 w = weighted ? weights[s] / sum : glm::vec4(0.0f);
      // an influence left at weight 0 names joint 0, which every skin has: nothing reads past it
      glm::uvec4 j(0u);
      for (int c = 0; c < 4; ++c)
        if (w[c] > 0.0f) {
          j[c] = joints[s][c];
          if (out.jointBounds.size() <= j[c]) out.jointBounds.resize(j[c] + 1);
          out.jointBounds[j[c]].add(out.vertices[v].position);
        }
      out.joints.push_back(j);
      out.weights.push_back(w);
    }
  }
  Bounds unmoved;  // last: the vertices no joint moves
  for (std::size_t v = 0; v < source.size(); ++v)
    if (out.weights[v * sets] + (sets > 1 ? out.weights[v * sets + 1] : glm::vec4(0.0f)) ==
        glm::vec4(0.0f))
      unmoved.add(out.vertices[v].position);
  out.jointBounds.push_back(unmoved);
}

}  // namespace

std::vector<std::uint32_t> triangulate(const std::vector<std::uint32_t>& order, int mode) {
  std::vector<std::uint32_t> out;
  const std::size_t n = order.size();
  if (mode == kTriangles) {
    out.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n - n % 3));
  } else if (mode == kStrip) {
    for (std::size_t i = 2; i < n; ++i) {
      // Every other triangle of a strip is reversed so that all keep the first one's winding.
      if (i % 2 == 0)
        out.insert(out.end(), {order[i - 2], order[i - 1], order[i]});
      else
        out.insert(out.end(), {order[i - 1], order[i - 2], order[i]});
    }
  } else if (mode == kFan) {
    for (std::size_t i = 2; i < n; ++i) out.insert(out.end(), {order[0], order[i - 1], order[i]});
  }
  return out;
}

bool buildPrimitive(const PrimitiveInput& in, Primitive& out, BuildReport& report) {
  if (in.mode != kTriangles && in.mode != kStrip && in.mode != kFan) return false;
  const std::size_t vertexCount = in.positions.size() / 3;
  std::vector<std::uint32_t> order = in.indices;
  if (order.empty()) {
    order.resize(vertexCount);
    std::iota(order.begin(), order.end(), 0u);
  }
  const std::vector<std::uint32_t> triangles = triangulate(order, in.mode);

  auto position = [&](std::uint32_t i) {
    return glm::vec3(in.positions[3 * i], in.positions[3 * i + 1], in.positions[3 * i + 2]);
  };
  auto texcoord = [&](std::uint32_t i) {
    return in.texcoords.empty() ? glm::vec2(0.0f)
                                : glm::vec2(in.texcoords[2 * i], in.texcoords[2 * i + 1]);
  };

  // Keep the triangles whose corners exist and are finite.
  std::vector<std::uint32_t> kept;
  kept.reserve(triangles.size());
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
    bool ok = true;
    for (int k = 0; k < 3; ++k)
      ok = ok && triangles[t + k] < vertexCount && finite(position(triangles[t + k]));
    if (ok)
      kept.insert(kept.end(), triangles.begin() + static_cast<std::ptrdiff_t>(t),
                  triangles.begin() + static_cast<std::ptrdiff_t>(t + 3));
    else
      ++report.droppedTriangles;
  }

  out.vertices.clear();
  out.indices.clear();
  std::vector<std::uint32_t> source;  // the input vertex of each output vertex
  out.hasTexcoords = !in.texcoords.empty();
  const bool flat = in.normals.empty();
  if (flat) {
    // Flat normals need one vertex per corner, each carrying its face's normal.
    for (std::size_t t = 0; t < kept.size(); t += 3) {
      const glm::vec3 a = position(kept[t]), b = position(kept[t + 1]), c = position(kept[t + 2]);
      const glm::vec3 n = faceNormal(a, b, c);
      const float len = glm::length(n);
      const glm::vec3 unit = len > 0.0f && std::isfinite(len) ? n / len : glm::vec3(0.0f);
      for (int k = 0; k < 3; ++k) {
        out.indices.push_back(static_cast<std::uint32_t>(out.vertices.size()));
        out.vertices.push_back({position(kept[t + k]), unit, texcoord(kept[t + k])});
        source.push_back(kept[t + k]);
      }
    }
  } else {
    out.vertices.resize(vertexCount);
    std::vector<glm::vec3> faceSum(vertexCount, glm::vec3(0.0f));
    for (std::size_t t = 0; t < kept.size(); t += 3) {
      const glm::vec3 n =
          faceNormal(position(kept[t]), position(kept[t + 1]), position(kept[t + 2]));
      if (finite(n))
        for (int k = 0; k < 3; ++k) faceSum[kept[t + k]] += n;
    }
    for (std::size_t i = 0; i < vertexCount; ++i) {
      glm::vec3 n(in.normals[3 * i], in.normals[3 * i + 1], in.normals[3 * i + 2]);
      float len = finite(n) ? glm::length(n) : 0.0f;
      if (!(len > 1e-6f) || !std::isfinite(len)) {
        // An unusable normal would turn into NaN or black: use the area-weighted face normal
        // instead.
        n = faceSum[i];
        len = glm::length(n);
        ++report.repairedNormals;
      }
      const glm::vec3 unit =
          len > 0.0f && std::isfinite(len) ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
      out.vertices[i] = {position(static_cast<std::uint32_t>(i)), unit,
                         texcoord(static_cast<std::uint32_t>(i))};
    }
    out.indices = std::move(kept);
    source.resize(vertexCount);
    std::iota(source.begin(), source.end(), 0u);
  }
  const auto finiteOr0 = [](float v) { return std::isfinite(v) ? v : 0.0f; };
  out.colors = gather<4>(in.colors, source, [](float v) {
    return std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 1.0f;
  });
  out.tangents = gather<4>(in.tangents, source, finiteOr0);
  out.texcoords1 = gather<2>(in.texcoords1, source, finiteOr0);
  out.flatNormals = flat;
  out.joints.clear(), out.weights.clear(), out.jointBounds.clear();
  if (!in.joints.empty()) gatherSkin(in, source, out, report);
  out.targets.clear();
  for (const auto& t : in.targets) {
    auto& target = out.targets.emplace_back();
    target.positions = gather<3>(t.positions, source, finiteOr0);
    target.normals = gather<3>(t.normals, source, finiteOr0);
    target.tangents = gather<3>(t.tangents, source, finiteOr0);
    for (const glm::vec3& d : target.positions) target.positionDeltas.add(d);
  }
  out.bounds = Bounds{};
  for (const std::uint32_t i : out.indices) out.bounds.add(out.vertices[i].position);
  return true;
}

}  // namespace illum
