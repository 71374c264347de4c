#include "scene/Pose.hpp"

#include "scene/Scene.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

namespace illum {

glm::dmat4 NodeTransform::matrix() const {
  return glm::translate(glm::dmat4(1.0), translation) * glm::mat4_cast(rotation) *
         glm::scale(glm::dmat4(1.0), scale);
}

namespace {

// A clip's time for scene time t: it plays from 0 and repeats over its duration.
double clipTime(const Clip& clip, double t) {
  if (!(clip.duration > 0.0)) return 0.0;
  const double local = std::fmod(t, clip.duration);
  return local < 0.0 ? local + clip.duration : local;
}

void apply(const Clip& clip, double t, std::vector<NodeTransform>& locals) {
  double value[4];
  for (const Channel& c : clip.channels) {
    const Sampler& sampler = clip.samplers[static_cast<std::size_t>(c.sampler)];
    NodeTransform& n = locals[static_cast<std::size_t>(c.node)];
    if (c.path == ChannelPath::Weights) {
      std::vector<double> weights(static_cast<std::size_t>(sampler.width));
      sampler.sample(t, false, weights.data());
      for (std::size_t i = 0; i < n.weights.size() && i < weights.size(); ++i)
        n.weights[i] = static_cast<float>(weights[i]);
      continue;
    }
    sampler.sample(t, c.path == ChannelPath::Rotation, value);
    if (c.path == ChannelPath::Translation) n.translation = {value[0], value[1], value[2]};
    if (c.path == ChannelPath::Scale) n.scale = {value[0], value[1], value[2]};
    if (c.path == ChannelPath::Rotation)
      n.rotation = glm::dquat(value[3], value[0], value[1], value[2]);
  }
}

// What the morph targets may add to a position at these weights: Σ w_i Δ_i lies in this box.
Bounds morphReach(const Primitive& p, const std::vector<float>& weights) {
  Bounds reach;
  reach.min = reach.max = glm::vec3(0.0f);
  for (std::size_t i = 0; i < p.targets.size() && i < weights.size(); ++i) {
    const Bounds& d = p.targets[i].positionDeltas;
    if (!d.valid()) continue;
    const glm::vec3 a = weights[i] * d.min, b = weights[i] * d.max;
    reach.min += glm::min(a, b);
    reach.max += glm::max(a, b);
  }
  return reach;
}

bool finite(const glm::mat4& m) {
  for (int c = 0; c < 16; ++c)
    if (!std::isfinite(m[c / 4][c % 4])) return false;
  return true;
}

Bounds widened(const Bounds& b, const Bounds& reach) {
  if (!b.valid()) return b;
  Bounds out;
  out.add(b.min + reach.min);
  out.add(b.max + reach.max);
  return out;
}

// A skinned vertex is a convex blend of its joints' moves, so it lies within the union of each
// joint's vertices' bounds moved by that joint (docs/lighting.md, "Animation").
Bounds posedBounds(const Mesh& mesh, const Pose& pose) {
  Bounds out;
  for (const Primitive& p : mesh.primitives) {
    const Bounds reach = morphReach(p, pose.weights);
    if (pose.joints.empty() || p.jointBounds.empty()) {
      out.add(widened(p.bounds, reach));
      continue;
    }
    for (std::size_t j = 0; j + 1 < p.jointBounds.size(); ++j)
      if (j < pose.joints.size())
        out.add(widened(p.jointBounds[j], reach).transformed(pose.joints[j]));
    out.add(widened(p.jointBounds.back(), reach));
  }
  return out;
}

}  // namespace

void poseHierarchy(Scene& scene, double seconds) {
  Hierarchy& h = scene.hierarchy;
  if (h.nodes.empty()) return;
  std::vector<NodeTransform> locals(h.nodes.size());
  for (std::size_t i = 0; i < h.nodes.size(); ++i) locals[i] = h.nodes[i].rest;
  const auto& clips = scene.animation.clips;
  for (std::size_t c = 0; c < clips.size(); ++c)
    if (scene.animation.playing[c]) apply(clips[c], clipTime(clips[c], seconds), locals);
  for (std::size_t i = 0; i < h.nodes.size(); ++i) {
    Node& n = h.nodes[i];
    const glm::dmat4 local = n.matrix ? *n.matrix : locals[i].matrix();
    n.world = n.parent >= 0 ? h.nodes[static_cast<std::size_t>(n.parent)].world * local : local;
  }
  for (const Attachment& a : h.attachments) {
    const Node& node = h.nodes[static_cast<std::size_t>(a.node)];
    // Keys can take a world past single precision: a light or camera then stays where it was,
    // an instance is hidden (GpuScene draws no singular one), so no Inf reaches a pixel.
    const glm::mat4 world = a.placement * glm::mat4(node.world);
    const bool usable = finite(world);
    if (a.kind == Attachment::Kind::Light) {
      if (node.moves && usable) scene.lights[static_cast<std::size_t>(a.index)].place(world);
      continue;
    }
    if (a.kind == Attachment::Kind::Camera) {
      Camera& camera = scene.cameras[static_cast<std::size_t>(a.index)];
      if (node.moves && usable && camera.place(world) && a.index == scene.cameraIndex)
        scene.camera = camera;
      continue;
    }
    MeshInstance& instance = scene.instances[static_cast<std::size_t>(a.index)];
    instance.world = usable ? world : glm::mat4(0.0f);
    if (!instance.pose) continue;
    Pose& pose = *instance.pose;
    const auto& weights = locals[static_cast<std::size_t>(a.node)].weights;
    pose.weights.assign(weights.begin(), weights.end());
    if (instance.skin >= 0) {
      const Skin& skin = h.skins[static_cast<std::size_t>(instance.skin)];
      const glm::dmat4 toMesh = glm::inverse(node.world);
      pose.joints.resize(skin.joints.size());
      for (std::size_t j = 0; j < skin.joints.size(); ++j) {
        pose.joints[j] = glm::mat4(
            toMesh * h.nodes[static_cast<std::size_t>(skin.joints[j])].world * skin.inverseBind[j]);
        if (!finite(pose.joints[j])) instance.world = glm::mat4(0.0f);  // hidden, as above
      }
    }
    pose.bounds = posedBounds(scene.meshes[static_cast<std::size_t>(instance.mesh)], pose);
  }
}

}  // namespace illum
