#pragma once
#include "scene/Keyframes.hpp"
#include "scene/Nodes.hpp"
#include "scene/SceneLimits.hpp"

#include <vector>

namespace tinygltf {
class Model;
}

namespace illum {

// glTF skins and animations, read once the traversal has numbered the nodes it visits: `slot`
// maps each glTF node to its Hierarchy::nodes index (-1: not in the scene drawn). Each bound is
// checked before anything is read, and a bad value throws Error naming the skin or animation.

// The glTF nodes an animation channel targets.
std::vector<bool> animatedNodes(const tinygltf::Model& model);
Skin convertSkin(const tinygltf::Model& model, int index, const std::vector<int>& slot,
                 SceneBudget& budget);
// Channels on nodes outside the scene drawn are left out (they move nothing drawn).
Clip convertAnimation(const tinygltf::Model& model, int index, const std::vector<int>& slot,
                      SceneBudget& budget);

}  // namespace illum
