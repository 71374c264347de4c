#include "gpu/GpuPoses.hpp"

#include "shared/bindings.h"

#include <glm/gtc/type_ptr.hpp>

namespace illum {

namespace {
// Morph deltas as pose.comp reads them: per target, per vertex, position, normal and tangent
// (zero where the target has none).
std::vector<glm::vec4> packDeltas(const Primitive& p) {
  const std::size_t n = p.vertices.size();
  std::vector<glm::vec4> out(p.targets.size() * n * 3, glm::vec4(0.0f));
  for (std::size_t t = 0; t < p.targets.size(); ++t) {
    const auto& target = p.targets[t];
    const std::vector<glm::vec3>* streams[] = {&target.positions, &target.normals,
                                               &target.tangents};
    for (std::size_t k = 0; k < 3; ++k)
      for (std::size_t v = 0; v < streams[k]->size() && v < n; ++v)
        out[(t * n + v) * 3 + k] = glm::vec4((*streams[k])[v], 0.0f);
  }
  return out;
}

bool samePose(const Pose& a, const Pose& b) {
  return a.joints == b.joints && a.weights == b.weights;
}
}  // namespace

GpuPoses::GpuPoses(const Scene& scene, const std::vector<std::vector<RestStreams>>& rest)
    : scene_(scene),
      rest_(rest),
      skinning_(scene.meshes.size()),
      slots_(scene.instances.size(), -1) {
  for (std::size_t i = 0; i < scene.instances.size(); ++i) {
    const MeshInstance& instance = scene.instances[i];
    if (!instance.pose) continue;
    const auto mesh = static_cast<std::size_t>(instance.mesh);
    const auto& primitives = scene.meshes[mesh].primitives;
    if (skinning_[mesh].empty())
      for (const Primitive& p : primitives) {
        Skinning& s = skinning_[mesh].emplace_back();
        s.joints.upload(std::span<const glm::uvec4>(p.joints));
        s.weights.upload(std::span<const glm::vec4>(p.weights));
        const auto deltas = packDeltas(p);
        s.deltas.upload(std::span<const glm::vec4>(deltas));
      }
    slots_[i] = static_cast<int>(posed_.size());
    Posed& posed = posed_.emplace_back();
    posed.instance = i;
    for (std::size_t p = 0; p < primitives.size(); ++p) {
      posed.vertices.emplace_back().upload(nullptr, primitives[p].vertices.size() * sizeof(Vertex));
      auto& tangents = posed.tangents.emplace_back();
      if (rest_[mesh][p].tangents)
        tangents.upload(nullptr, primitives[p].vertices.size() * sizeof(glm::vec4));
    }
  }
}

const gl::Buffer& GpuPoses::vertices(std::size_t instance, std::size_t primitive) const {
  return posed_[static_cast<std::size_t>(slots_[instance])].vertices[primitive];
}

const gl::Buffer& GpuPoses::tangents(std::size_t instance, std::size_t primitive) const {
  return posed_[static_cast<std::size_t>(slots_[instance])].tangents[primitive];
}

void GpuPoses::update(ShaderLibrary& shaders) {
  bool dispatched = false;
  for (Posed& posed : posed_) {
    const MeshInstance& instance = scene_.instances[posed.instance];
    const Pose& pose = *instance.pose;
    if (posed.current && samePose(pose, posed.last)) continue;
    posed.last = pose;
    posed.current = true;
    const bool skinned = !pose.joints.empty(), morphed = !pose.weights.empty();
    if (skinned) {
      posed.jointMatrices.upload(std::span<const glm::mat4>(pose.joints));
      posed.jointMatrices.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_POSE_JOINT_MATRICES);
    }
    const auto mesh = static_cast<std::size_t>(instance.mesh);
    const auto& primitives = scene_.meshes[mesh].primitives;
    for (std::size_t p = 0; p < primitives.size(); ++p) {
      const Primitive& primitive = primitives[p];
      const RestStreams& rest = rest_[mesh][p];
      std::vector<std::string> defines;
      if (skinned) defines.push_back("SKINNED");
      if (morphed) defines.push_back("MORPHED");
      if (rest.tangents) defines.push_back("HAS_TANGENTS");
      const gl::Program& program = shaders.compute("pose.comp", defines);
      program.use();
      const auto count = static_cast<GLuint>(primitive.vertices.size());
      program.set("uVertexCount", static_cast<int>(count));
      program.set("uFlatNormals", primitive.flatNormals ? 1 : 0);
      rest.vertices.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_POSE_REST);
      posed.vertices[p].bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_POSE_POSED);
      if (rest.tangents) {
        rest.tangents->bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_POSE_REST_TANGENTS);
        posed.tangents[p].bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_POSE_POSED_TANGENTS);
      }
      const Skinning& s = skinning_[mesh][p];
      if (skinned) {
        program.set("uInfluenceSets", primitive.influenceSets);
        s.joints.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_POSE_JOINTS);
        s.weights.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_POSE_WEIGHTS);
      }
      if (morphed) {
        std::vector<glm::vec4> weights(MORPH_TARGETS_MAX / 4, glm::vec4(0.0f));
        for (std::size_t t = 0; t < pose.weights.size() && t < MORPH_TARGETS_MAX; ++t)
          weights[t / 4][static_cast<int>(t % 4)] = pose.weights[t];
        program.set("uTargets", static_cast<int>(primitive.targets.size()));
        program.set("uMorphWeights", std::span<const glm::vec4>(weights));
        s.deltas.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_POSE_DELTAS);
      }
      glDispatchCompute((count + POSE_GROUP - 1) / POSE_GROUP, 1, 1);
      dispatched = true;
    }
  }
  // the draws read what the dispatches wrote as vertex attributes
  if (dispatched) glMemoryBarrier(GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT);
}

}  // namespace illum
