#include "support/Skinning.hpp"

#include <cmath>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

namespace illum::test {

namespace {

// Every node's transform and morph weights at t (`local`), and its world transform, by recursion
// over its parents.
std::vector<glm::dmat4> nodeWorlds(const Scene& scene, double t,
                                   std::vector<NodeTransform>& local) {
  const Hierarchy& h = scene.hierarchy;
  local.resize(h.nodes.size());
  for (std::size_t i = 0; i < h.nodes.size(); ++i) local[i] = h.nodes[i].rest;
  for (std::size_t c = 0; c < scene.animation.clips.size(); ++c) {
    if (!scene.animation.playing[c]) continue;
    const Clip& clip = scene.animation.clips[c];
    const double at = clip.duration > 0.0 ? t - clip.duration * std::floor(t / clip.duration) : 0.0;
    for (const Channel& channel : clip.channels) {
      const Sampler& s = clip.samplers[static_cast<std::size_t>(channel.sampler)];
      std::vector<double> v(static_cast<std::size_t>(s.width));
      s.sample(at, channel.path == ChannelPath::Rotation, v.data());
      NodeTransform& n = local[static_cast<std::size_t>(channel.node)];
      switch (channel.path) {
        case ChannelPath::Translation: n.translation = {v[0], v[1], v[2]}; break;
        case ChannelPath::Scale: n.scale = {v[0], v[1], v[2]}; break;
        case ChannelPath::Rotation: n.rotation = glm::dquat(v[3], v[0], v[1], v[2]); break;
        case ChannelPath::Weights:
          for (std::size_t i = 0; i < n.weights.size(); ++i)
            n.weights[i] = static_cast<float>(v[i]);
          break;
      }
    }
  }
  std::vector<glm::dmat4> world(h.nodes.size());
  std::vector<bool> done(h.nodes.size(), false);
  std::function<glm::dmat4(std::size_t)> of = [&](std::size_t i) {
    if (done[i]) return world[i];
    const Node& n = h.nodes[i];
    const glm::dmat4 m = n.matrix ? *n.matrix
                                  : glm::translate(glm::dmat4(1.0), local[i].translation) *
                                        glm::mat4_cast(local[i].rotation) *
                                        glm::scale(glm::dmat4(1.0), local[i].scale);
    world[i] = n.parent >= 0 ? of(static_cast<std::size_t>(n.parent)) * m : m;
    done[i] = true;
    return world[i];
  };
  for (std::size_t i = 0; i < h.nodes.size(); ++i) of(i);
  return world;
}

Primitive posedPrimitive(const Primitive& rest, const std::vector<float>& weights,
                         const std::vector<glm::dmat4>& joints) {
  Primitive out = rest;
  out.joints.clear(), out.weights.clear(), out.jointBounds.clear(), out.targets.clear();
  out.influenceSets = 0;
  out.bounds = Bounds{};
  const auto sets = static_cast<std::size_t>(rest.influenceSets);
  for (std::size_t v = 0; v < rest.vertices.size(); ++v) {
    glm::dvec3 p(rest.vertices[v].position), n(rest.vertices[v].normal), tangent(0.0);
    if (!rest.tangents.empty()) tangent = glm::dvec3(rest.tangents[v]);
    for (std::size_t i = 0; i < rest.targets.size() && i < weights.size(); ++i) {
      const auto& target = rest.targets[i];
      if (!target.positions.empty()) p += double(weights[i]) * glm::dvec3(target.positions[v]);
      if (!target.normals.empty()) n += double(weights[i]) * glm::dvec3(target.normals[v]);
      if (!target.tangents.empty()) tangent += double(weights[i]) * glm::dvec3(target.tangents[v]);
    }
    glm::dmat4 m(0.0);
    double total = 0.0;
    for (std::size_t s = 0; s < sets; ++s)
      for (int c = 0; c < 4; ++c) {
        const double w = rest.weights[v * sets + s][c];
        if (w > 0.0) m += w * joints[rest.joints[v * sets + s][c]];
        total += w;
      }
    if (!(total > 0.0)) m = glm::dmat4(1.0);
    const glm::dvec3 posed(m * glm::dvec4(p, 1.0));
    const glm::dvec3 normal = glm::transpose(glm::inverse(glm::dmat3(m))) * n;
    out.vertices[v].position = glm::vec3(posed);
    out.vertices[v].normal = glm::vec3(glm::normalize(normal));
    if (!rest.tangents.empty())
      out.tangents[v] = glm::vec4(glm::vec3(glm::dmat3(m) * tangent), rest.tangents[v].w);
  }
  if (rest.flatNormals)
    for (std::size_t v = 0; v + 2 < out.vertices.size(); v += 3) {
      const glm::dvec3 a(out.vertices[v].position), b(out.vertices[v + 1].position),
          c(out.vertices[v + 2].position);
      const glm::dvec3 face = glm::cross(b - a, c - a);
      const glm::vec3 unit =
          glm::length(face) > 0.0 ? glm::vec3(glm::normalize(face)) : glm::vec3(0.0f);
      for (int k = 0; k < 3; ++k) out.vertices[v + static_cast<std::size_t>(k)].normal = unit;
    }
  for (const std::uint32_t i : out.indices) out.bounds.add(out.vertices[i].position);
  return out;
}

}  // namespace

Scene referencePosed(const Scene& scene, double t) {
  Scene out = scene;
  std::vector<NodeTransform> local;
  const std::vector<glm::dmat4> world = nodeWorlds(scene, t, local);
  for (const Attachment& a : scene.hierarchy.attachments) {
    if (a.kind != Attachment::Kind::Instance) continue;
    MeshInstance& instance = out.instances[static_cast<std::size_t>(a.index)];
    const glm::dmat4 meshWorld = world[static_cast<std::size_t>(a.node)];
    instance.world = glm::mat4(glm::dmat4(a.placement) * meshWorld);
    if (!instance.pose) continue;
    std::vector<glm::dmat4> joints;
    if (instance.skin >= 0) {
      const Skin& skin = scene.hierarchy.skins[static_cast<std::size_t>(instance.skin)];
      for (std::size_t j = 0; j < skin.joints.size(); ++j)
        joints.push_back(glm::inverse(meshWorld) * world[static_cast<std::size_t>(skin.joints[j])] *
                         skin.inverseBind[j]);
    }
    const std::vector<float>& weights = local[static_cast<std::size_t>(a.node)].weights;
    Mesh posed{scene.meshes[static_cast<std::size_t>(instance.mesh)].name + " (posed)", {}};
    for (const Primitive& p : scene.meshes[static_cast<std::size_t>(instance.mesh)].primitives)
      posed.primitives.push_back(posedPrimitive(p, weights, joints));
    instance.mesh = static_cast<int>(out.meshes.size());
    instance.pose.reset();
    instance.skin = -1;
    out.meshes.push_back(std::move(posed));
  }
  out.hierarchy = {};
  out.animation.clips.clear();
  out.animation.playing.clear();
  return out;
}

}  // namespace illum::test
