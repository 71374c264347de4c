#pragma once
#include "scene/Scene.hpp"
#include "scene/SceneLimits.hpp"

#include <vector>

namespace tinygltf {
class Model;
}

namespace illum {

// One glTF mesh as the engine draws it: each primitive's attributes checked against the formats
// glTF 2.0 allows and charged to the budget before they are read, then triangulated, given flat
// normals where it has none, tangents where a normal map needs them, and its skin (JOINTS_n,
// WEIGHTS_n, read where `skinned`) and morph targets. Throws Error naming the primitive; logs what
// it skips (point and line primitives) or repairs.
Mesh convertMesh(const tinygltf::Model& model, int index, const std::vector<Material>& materials,
                 SceneBudget& budget, bool skinned);

}  // namespace illum
