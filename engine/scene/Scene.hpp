#pragma once
#include "scene/Animation.hpp"
#include "scene/Bounds.hpp"
#include "scene/Camera.hpp"
#include "scene/Light.hpp"
#include "scene/LightGenerator.hpp"
#include "scene/Material.hpp"
#include "scene/Nodes.hpp"

#include <cstdint>
#include <filesystem>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace illum {

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 texcoord;
};

// Indexed triangles with one material; flat-normal primitives are stored unindexed-by-corner.
// The attributes only some primitives have are separate streams, per vertex or empty.
struct Primitive {
  std::vector<Vertex> vertices;
  std::vector<glm::vec4> colors;      // COLOR_0, linear RGBA in [0, 1]
  std::vector<glm::vec2> texcoords1;  // TEXCOORD_1, where a material reads it
  std::vector<glm::vec4> tangents;    // TANGENT (local xyz, w the bitangent sign), given or
                                      // generated; only where the material has a normal map
  std::vector<std::uint32_t> indices;
  int material = -1;  // -1: the glTF default material
  bool hasTexcoords = false;
  bool flatNormals = false;  // one vertex per corner with its face's normal (no NORMAL given)
  Bounds bounds;
  // Skinning: `influenceSets` (1 or 2: JOINTS_0/WEIGHTS_0, and JOINTS_1/WEIGHTS_1) groups of four
  // per vertex, vertex-major; the weights are divided by their sum, and a vertex whose weights
  // sum to 0 has all four 0 and stays where its mesh's node puts it.
  int influenceSets = 0;
  std::vector<glm::uvec4> joints;
  std::vector<glm::vec4> weights;
  // The bounds of the vertices each joint moves, by joint index, and last of those no joint moves:
  // a posed primitive lies within the union of each joint's bounds moved by that joint.
  std::vector<Bounds> jointBounds;
  struct MorphTarget {
    std::vector<glm::vec3> positions, normals, tangents;  // per vertex, or empty
    Bounds positionDeltas;
  };
  std::vector<MorphTarget> targets;
  std::size_t triangleCount() const { return indices.size() / 3; }
};

struct Mesh {
  std::string name;
  std::vector<Primitive> primitives;
};

// What a skinned or morphed instance's vertices are posed with (on the GPU, GpuScene), and the
// bounds of that pose in its mesh's space.
struct Pose {
  std::vector<glm::mat4> joints;  // the skin's joint matrices; empty: not skinned
  std::vector<float> weights;     // morph target weights; empty: no morph targets
  Bounds bounds;
};

// One node's use of a mesh; `world` may mirror (negative determinant), which reverses the winding.
struct MeshInstance {
  int mesh = 0;
  glm::mat4 world{1.0f};
  int skin = -1;               // Hierarchy::skins
  std::optional<Pose> pose{};  // skinned or morphed: its vertices move
  bool mirrored() const;
  Bounds bounds(const Mesh& mesh) const;  // in the mesh's space, posed
};

struct TextureImage {
  std::string name;
  int width = 0, height = 0;
  // RGBA8, row 0 at the top (as glTF images are stored); textures of one image share it
  std::shared_ptr<const std::vector<std::uint8_t>> rgba;
  int minFilter = 0, magFilter = 0, wrapS = 0, wrapT = 0;  // GL enums; 0: glTF default
};

struct Scene {
  std::string source;  // the file it came from, for messages
  // every file it read (canonical): an output never replaces one
  std::vector<std::filesystem::path> inputs;
  std::vector<Mesh> meshes;
  std::vector<MeshInstance> instances;
  std::vector<Material> materials;
  std::vector<TextureImage> textures;
  std::vector<Light> lights;
  std::optional<Camera>
      camera;            // the one drawn: a glTF file's first (or --camera N's), a scene file's
  int cameraIndex = -1;  // which of `cameras` it is (-1: a scene file's own)
  std::vector<Camera> cameras;       // every camera of a glTF file, depth first over its scene
  std::optional<glm::vec3> ambient;  // extras.illum.ambient of the glTF scene
  glm::vec3 background{0.0f};        // linear radiance where no geometry is (the sky)
  Animation animation;
  Hierarchy hierarchy;  // the glTF nodes that animations, skins and morph targets need
  float time =
      0.0f;  // what it was posed at when loaded (a scene file's "time"): where a clock starts
  std::vector<LightGenerator> generators;  // a scene file's; their lights follow the fixed ones
  std::size_t fixedLights = 0;             // lights before the generated ones
  bool defaultLight = true;  // lit by the default light if it has none (scene file "defaultLight")
  std::optional<std::string> defaultPath,
      defaultModel;  // a scene file's preferred --path and --model

  Bounds bounds() const;
  std::size_t triangleCount() const;
  const Material& material(int index) const;  // -1 gives the glTF default material
};

}  // namespace illum
