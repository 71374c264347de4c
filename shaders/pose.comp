// Poses one primitive of a skinned or morphed instance (docs/lighting.md, "Animation"): the morph
// targets add Σ w_i·Δ_i to the rest position, normal and tangent, then the skin moves them by the
// weighted sum of its joint matrices, the normal by that sum's inverse transpose. Writes the
// vertex (and tangent) stream the instance's draws read. Variants: SKINNED, MORPHED, HAS_TANGENTS.
#include "shared/bindings.h"

layout(local_size_x = POSE_GROUP) in;

// Vertex (engine/scene/Scene.hpp): position, normal, texcoord, eight floats
layout(std430, binding = BINDING_POSE_REST) readonly buffer Rest { float rest[]; };
layout(std430, binding = BINDING_POSE_POSED) writeonly buffer Posed { float posed[]; };
#ifdef HAS_TANGENTS
layout(std430, binding = BINDING_POSE_REST_TANGENTS) readonly buffer RestTangents {
  vec4 restTangents[];
};
layout(std430, binding = BINDING_POSE_POSED_TANGENTS) writeonly buffer PosedTangents {
  vec4 posedTangents[];
};
#endif
#ifdef SKINNED
layout(std430, binding = BINDING_POSE_JOINTS) readonly buffer Joints { uvec4 joints[]; };
layout(std430, binding = BINDING_POSE_WEIGHTS) readonly buffer Weights { vec4 weights[]; };
layout(std430, binding = BINDING_POSE_JOINT_MATRICES) readonly buffer JointMatrices {
  mat4 jointMatrices[];
};
uniform int uInfluenceSets;  // 1 or 2: four or eight influences
#endif
#ifdef MORPHED
// per target, per vertex: the position, normal and tangent deltas
layout(std430, binding = BINDING_POSE_DELTAS) readonly buffer Deltas { vec4 deltas[]; };
uniform vec4 uMorphWeights[MORPH_TARGETS_MAX / 4];
uniform int uTargets;
#endif
uniform int uVertexCount;
uniform bool uFlatNormals;  // one vertex per corner: its face's normal, from the posed corners

struct Moved {
  vec3 position, normal, tangent;
};

Moved morphed(uint v) {
  Moved m;
  m.position = vec3(rest[8u * v], rest[8u * v + 1u], rest[8u * v + 2u]);
  m.normal = vec3(rest[8u * v + 3u], rest[8u * v + 4u], rest[8u * v + 5u]);
  m.tangent = vec3(0.0);
#ifdef HAS_TANGENTS
  m.tangent = restTangents[v].xyz;
#endif
#ifdef MORPHED
  for (int i = 0; i < uTargets; ++i) {
    const float w = uMorphWeights[i / 4][i % 4];
    if (w == 0.0) continue;
    const uint at = (uint(i) * uint(uVertexCount) + v) * 3u;
    m.position += w * deltas[at].xyz;
    m.normal += w * deltas[at + 1u].xyz;
    m.tangent += w * deltas[at + 2u].xyz;
  }
#endif
  return m;
}

// Σ_j w_j·J_j; a vertex no joint moves (weights summing to 0) stays as its mesh's node puts it.
mat4 skinMatrix(uint v) {
#ifdef SKINNED
  mat4 m = mat4(0.0);
  float total = 0.0;
  for (int s = 0; s < uInfluenceSets; ++s) {
    const uint at = v * uint(uInfluenceSets) + uint(s);
    // the loader checks every weighted joint against the skin; a clamp keeps any other in bounds
    const uvec4 j = min(joints[at], uvec4(uint(jointMatrices.length()) - 1u));
    const vec4 w = weights[at];
    m += w.x * jointMatrices[j.x] + w.y * jointMatrices[j.y] + w.z * jointMatrices[j.z] +
         w.w * jointMatrices[j.w];
    total += w.x + w.y + w.z + w.w;
  }
  return total > 0.0 ? m : mat4(1.0);
#else
  return mat4(1.0);
#endif
}

vec3 posedPosition(Moved m, mat4 skin) { return (skin * vec4(m.position, 1.0)).xyz; }

vec3 unitOr(vec3 v, vec3 fallback) {
  const float len = length(v);
  return len > 0.0 && !isinf(len) ? v / len : fallback;
}

void main() {
  const uint v = gl_GlobalInvocationID.x;
  if (v >= uint(uVertexCount)) return;
  const Moved m = morphed(v);
  const mat4 skin = skinMatrix(v);
  const vec3 p = posedPosition(m, skin);
  const mat3 a = mat3(skin);
  // The inverse transpose up to a positive scale: the cofactors, signed by the determinant. A
  // singular sum (a joint scaled to 0) still gives a direction.
  const mat3 cofactors = mat3(cross(a[1], a[2]), cross(a[2], a[0]), cross(a[0], a[1]));
  const float sign = dot(a[0], cofactors[0]) < 0.0 ? -1.0 : 1.0;
  vec3 n = unitOr(sign * (cofactors * m.normal), vec3(0.0, 0.0, 1.0));
  if (uFlatNormals) {
    const uint first = v - v % 3u;
    vec3 corners[3];
    for (uint k = 0u; k < 3u; ++k) {
      const uint c = first + k;
      corners[k] = c == v ? p : posedPosition(morphed(c), skinMatrix(c));
    }
    n = unitOr(cross(corners[1] - corners[0], corners[2] - corners[0]), vec3(0.0));
  }
  posed[8u * v] = p.x;
  posed[8u * v + 1u] = p.y;
  posed[8u * v + 2u] = p.z;
  posed[8u * v + 3u] = n.x;
  posed[8u * v + 4u] = n.y;
  posed[8u * v + 5u] = n.z;
  posed[8u * v + 6u] = rest[8u * v + 6u];
  posed[8u * v + 7u] = rest[8u * v + 7u];
#ifdef HAS_TANGENTS
  // a mirroring skin reverses the frame's handedness, as the normal's sign does
  posedTangents[v] = vec4(a * m.tangent, restTangents[v].w * sign);
#endif
}
