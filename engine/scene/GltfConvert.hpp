#pragma once
#include "scene/Scene.hpp"

#include <optional>

namespace tinygltf {
class Model;
class Node;
struct Camera;
struct Scene;
}  // namespace tinygltf

namespace illum {

// glTF element -> engine object, each validated (a bad value throws Error naming the element).
Material convertMaterial(const tinygltf::Model& model, int index);
// The textures, each image decoded once (several at a time) and only where a material reads it and
// `pixels`; the others keep their header's size and no pixels.
std::vector<TextureImage> convertTextures(const tinygltf::Model& model,
                                          const std::vector<Material>& materials, bool pixels);
Camera convertCamera(const tinygltf::Camera& camera, const glm::mat4& world, int index);
std::optional<Light> nodeLight(const tinygltf::Model& model, const tinygltf::Node& node,
                               int nodeIndex, const glm::mat4& world);
std::optional<glm::vec3> sceneAmbient(const tinygltf::Scene& scene);

}  // namespace illum
