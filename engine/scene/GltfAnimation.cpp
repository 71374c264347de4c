#include "scene/GltfAnimation.hpp"

#include "scene/GltfAccessor.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"
#include "util/Printable.hpp"

#include <tiny_gltf.h>
#include <algorithm>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <map>

namespace illum {

namespace {

const tinygltf::Accessor& accessorOf(const tinygltf::Model& model, int index,
                                     const std::string& what) {
  if (index < 0 || index >= static_cast<int>(model.accessors.size()))
    throw Error(what + " refers to accessor " + std::to_string(index) + ", which does not exist");
  return model.accessors[static_cast<std::size_t>(index)];
}

// The morph target count of a node's mesh (glTF: every primitive of a mesh has as many).
std::size_t targetCount(const tinygltf::Model& model, int node) {
  const int mesh = model.nodes[static_cast<std::size_t>(node)].mesh;
  if (mesh < 0 || mesh >= static_cast<int>(model.meshes.size()) ||
      model.meshes[static_cast<std::size_t>(mesh)].primitives.empty())
    return 0;
  return model.meshes[static_cast<std::size_t>(mesh)].primitives[0].targets.size();
}

// A sampler's input: finite times that increase.
std::vector<float> keyTimes(const tinygltf::Model& model, int input, const std::string& what) {
  std::vector<float> times = readFloats(model, input, 1);
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k]))
      throw Error(what + ": keyframe time " + std::to_string(k) + " is not finite");
    if (k > 0 && !(times[k] > times[k - 1]))
      throw Error(what + ": keyframe times must increase (time " + std::to_string(k) +
                  " is not after time " + std::to_string(k - 1) + ")");
  }
  return times;
}

Sampler convertSampler(const tinygltf::Model& model, const tinygltf::AnimationSampler& src,
                       ChannelPath path, std::size_t width, const std::string& what,
                       SceneBudget& budget) {
  Sampler out;
  out.width = static_cast<int>(width);
  if (src.interpolation == "STEP")
    out.interpolation = Interpolation::Step;
  else if (src.interpolation == "CUBICSPLINE")
    out.interpolation = Interpolation::CubicSpline;
  else if (src.interpolation != "LINEAR" && !src.interpolation.empty())
    throw Error(what + ": interpolation " + excerpt(src.interpolation) +
                " is not STEP, LINEAR or CUBICSPLINE");
  const auto& input = accessorOf(model, src.input, what + " input");
  const auto& output = accessorOf(model, src.output, what + " output");
  const bool unorm = output.normalized && output.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT &&
                     output.componentType != TINYGLTF_COMPONENT_TYPE_INT &&
                     output.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  const bool floats = output.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT && !output.normalized;
  const int type = path == ChannelPath::Rotation  ? TINYGLTF_TYPE_VEC4
                   : path == ChannelPath::Weights ? TINYGLTF_TYPE_SCALAR
                                                  : TINYGLTF_TYPE_VEC3;
  if (input.type != TINYGLTF_TYPE_SCALAR || input.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT ||
      input.normalized)
    throw Error(what + ": its input must be SCALAR floats (glTF 2.0)");
  if (output.type != type ||
      !(floats || (unorm && (path == ChannelPath::Rotation || path == ChannelPath::Weights))))
    throw Error(what + ": its output must be " +
                (path == ChannelPath::Rotation  ? "VEC4"
                 : path == ChannelPath::Weights ? "SCALAR"
                                                : "VEC3") +
                " floats" +
                (path == ChannelPath::Rotation || path == ChannelPath::Weights
                     ? " or normalized integers"
                     : "") +
                " (glTF 2.0)");
  if (input.count == 0) throw Error(what + ": it has no keyframes");
  for (const auto* a : {&input, &output})  // before the products below, which could wrap
    if (a->count > limits::kKeyframes)
      throw Error(what + ": " + std::to_string(a->count) + " keyframes, over the limit of " +
                  std::to_string(limits::kKeyframes));
  // elements per key: CUBICSPLINE's three, and a weights output's one per target
  const std::uint64_t perKey = (out.interpolation == Interpolation::CubicSpline ? 3u : 1u) *
                               (type == TINYGLTF_TYPE_SCALAR ? width : 1u);
  if (output.count != input.count * perKey)
    throw Error(what + ": " + std::to_string(input.count) + " keyframe times need " +
                std::to_string(input.count * perKey) + " output elements, it has " +
                std::to_string(output.count));
  budget.keyframes(input.count + output.count * (type == TINYGLTF_TYPE_SCALAR ? 1u : width),
                   what + " keyframes");
  out.times = keyTimes(model, src.input, what);
  out.values =
      readFloats(model, src.output, type == TINYGLTF_TYPE_SCALAR ? 1 : static_cast<int>(width));
  for (float& v : out.values)
    if (!std::isfinite(v)) throw Error(what + ": a keyframe value is not finite");
  return out;
}

}  // namespace

std::vector<bool> animatedNodes(const tinygltf::Model& model) {
  std::vector<bool> animated(model.nodes.size(), false);
  for (const auto& animation : model.animations)
    for (const auto& channel : animation.channels)
      if (channel.target_node >= 0 && channel.target_node < static_cast<int>(animated.size()))
        animated[static_cast<std::size_t>(channel.target_node)] = true;
  return animated;
}

Skin convertSkin(const tinygltf::Model& model, int index, const std::vector<int>& slot,
                 SceneBudget& budget) {
  const auto& src = model.skins[static_cast<std::size_t>(index)];
  Skin skin;
  skin.name = src.name;
  const std::string what = "skin " + std::to_string(index);
  if (src.joints.empty()) throw Error(what + " has no joints");
  if (src.joints.size() > limits::kJoints)
    throw Error(what + " has " + std::to_string(src.joints.size()) + " joints, over the limit of " +
                std::to_string(limits::kJoints));
  for (const int joint : src.joints) {
    if (joint < 0 || joint >= static_cast<int>(slot.size()))
      throw Error(what + ": joint node " + std::to_string(joint) + " does not exist");
    if (slot[static_cast<std::size_t>(joint)] < 0)
      throw Error(what + ": joint node " + std::to_string(joint) + " is not in the scene drawn");
    skin.joints.push_back(slot[static_cast<std::size_t>(joint)]);
  }
  skin.inverseBind.assign(skin.joints.size(), glm::dmat4(1.0));  // absent: identities
  if (src.inverseBindMatrices >= 0) {
    const auto& a = accessorOf(model, src.inverseBindMatrices, what + " inverseBindMatrices");
    if (a.type != TINYGLTF_TYPE_MAT4 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
      throw Error(what + ": inverseBindMatrices must be MAT4 floats");
    if (a.count < skin.joints.size())
      throw Error(what + ": " + std::to_string(a.count) + " inverseBindMatrices for " +
                  std::to_string(skin.joints.size()) + " joints");
    // all of it is read: charged whole, and a zeros accessor as the zeros it expands to
    budget.keyframes(static_cast<std::uint64_t>(a.count) * 16, what + " inverseBindMatrices");
    const std::vector<float> m = readFloats(model, src.inverseBindMatrices, 16);
    for (std::size_t j = 0; j < skin.joints.size(); ++j) {
      skin.inverseBind[j] = glm::dmat4(glm::make_mat4(m.data() + 16 * j));
      for (int c = 0; c < 16; ++c)
        if (!std::isfinite(m[16 * j + static_cast<std::size_t>(c)]))
          throw Error(what + ": inverse bind matrix " + std::to_string(j) + " is not finite");
    }
  }
  return skin;
}

Clip convertAnimation(const tinygltf::Model& model, int index, const std::vector<int>& slot,
                      SceneBudget& budget) {
  const auto& src = model.animations[static_cast<std::size_t>(index)];
  const std::string at = "animation " + std::to_string(index);
  Clip clip;
  clip.name = src.name.empty() ? at : src.name;
  std::map<int, std::pair<int, std::size_t>> converted;  // glTF sampler -> clip sampler, width
  for (std::size_t c = 0; c < src.channels.size(); ++c) {
    const auto& channel = src.channels[c];
    const std::string what = at + " channel " + std::to_string(c);
    const int node = channel.target_node;
    if (node < 0) continue;  // (a target an extension defines)
    if (node >= static_cast<int>(model.nodes.size()))
      throw Error(what + " targets node " + std::to_string(node) + ", which does not exist");
    static const std::map<std::string, ChannelPath> paths = {
        {"translation", ChannelPath::Translation},
        {"rotation", ChannelPath::Rotation},
        {"scale", ChannelPath::Scale},
        {"weights", ChannelPath::Weights}};
    if (slot[static_cast<std::size_t>(node)] < 0) continue;  // moves nothing drawn
    const auto path = paths.find(channel.target_path);
    if (path == paths.end()) {
      log::warn("{}: target path {} is not supported; the channel is ignored", what,
                excerpt(channel.target_path));
      continue;
    }
    if (model.nodes[static_cast<std::size_t>(node)].matrix.size() == 16)
      throw Error(what + " targets node " + std::to_string(node) +
                  ", which has a matrix (glTF animates translation, rotation and scale)");
    const std::size_t width = path->second == ChannelPath::Weights    ? targetCount(model, node)
                              : path->second == ChannelPath::Rotation ? 4
                                                                      : 3;
    if (width == 0)
      throw Error(what + " animates the weights of node " + std::to_string(node) +
                  ", whose mesh has no morph targets");
    if (channel.sampler < 0 || channel.sampler >= static_cast<int>(src.samplers.size()))
      throw Error(what + " refers to sampler " + std::to_string(channel.sampler) +
                  ", which does not exist");
    auto [it, added] =
        converted.try_emplace(channel.sampler, static_cast<int>(clip.samplers.size()), width);
    if (added)
      clip.samplers.push_back(convertSampler(
          model, src.samplers[static_cast<std::size_t>(channel.sampler)], path->second, width,
          at + " sampler " + std::to_string(channel.sampler), budget));
    else if (it->second.second != width)
      throw Error(what + ": sampler " + std::to_string(channel.sampler) +
                  " serves channels of different widths");
    clip.channels.push_back({it->second.first, slot[static_cast<std::size_t>(node)], path->second});
  }
  // The duration is every sampler's, whether or not its channels move anything drawn.
  for (std::size_t k = 0; k < src.samplers.size(); ++k) {
    const std::string what = at + " sampler " + std::to_string(k);
    const auto& input = accessorOf(model, src.samplers[k].input, what + " input");
    if (input.count == 0 || input.count > limits::kKeyframes) continue;  // refused where used
    budget.keyframes(input.count, what + " keyframes");
    clip.duration = std::max(
        clip.duration, static_cast<double>(keyTimes(model, src.samplers[k].input, what).back()));
  }
  return clip;
}

}  // namespace illum
