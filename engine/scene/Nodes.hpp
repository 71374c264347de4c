#pragma once
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

namespace illum {

// A glTF node as animations see it: its local transform (TRS, or a matrix, which glTF does not let
// an animation target) and morph weights, and its posed world transform in its file's space.
struct NodeTransform {
  glm::dvec3 translation{0.0}, scale{1.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
  std::vector<float> weights;  // morph target weights: the node's, else its mesh's, else zeros
  glm::dmat4 matrix() const;   // T x R x S
};
struct Node {
  int parent = -1;     // Hierarchy::nodes, always before this node; -1: a root
  NodeTransform rest;  // as the file gives it, what a channel that does not play leaves
  std::optional<glm::dmat4> matrix;  // given as a matrix instead of TRS
  glm::dmat4 world{1.0};             // posed
  bool moves = false;                // an animation targets it or an ancestor
};

// glTF skin: joint j moves a vertex by inverse(world(mesh node)) x world(joint j) x inverseBind[j]
// (docs/lighting.md, "Animation").
struct Skin {
  std::string name;         // as the file gives it (may be empty)
  std::vector<int> joints;  // Hierarchy::nodes
  std::vector<glm::dmat4> inverseBind;
};

// Something placed by a node: posing sets its world to placement x world(node). The placement is
// a scene file's transform of the glTF file that holds the node (identity for a glTF scene).
struct Attachment {
  enum class Kind { Instance, Light, Camera };
  Kind kind;
  int index;  // into Scene::instances, Scene::lights or Scene::cameras
  int node;
  glm::mat4 placement{1.0f};
};

// The nodes of every glTF file of a scene, parents first, and what follows them. Empty for a scene
// with no animation, skin or morph target: only those need the nodes after loading.
struct Hierarchy {
  std::vector<Node> nodes;
  std::vector<Skin> skins;
  std::vector<Attachment> attachments;
};

}  // namespace illum
