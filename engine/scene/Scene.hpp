#pragma once
#include "scene/Animation.hpp"
#include "scene/Bounds.hpp"
#include "scene/Camera.hpp"
#include "scene/Light.hpp"
#include "scene/LightGenerator.hpp"
#include "scene/Material.hpp"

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
  Bounds bounds;
  std::size_t triangleCount() const { return indices.size() / 3; }
};

struct Mesh {
  std::string name;
  std::vector<Primitive> primitives;
};

// One node's use of a mesh; `world` may mirror (negative determinant), which reverses the winding.
struct MeshInstance {
  int mesh = 0;
  glm::mat4 world{1.0f};
  bool mirrored() const;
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
      camera;  // the one drawn: a glTF file's first (or --camera N's), a scene file's
  std::vector<Camera> cameras;       // every camera of a glTF file, depth first over its scene
  std::optional<glm::vec3> ambient;  // extras.illum.ambient of the glTF scene
  glm::vec3 background{0.0f};        // linear radiance where no geometry is (the sky)
  Animation animation;
  // What its files hold that illum does not draw (animations, skins, morph targets): logged when
  // loaded, listed by `illum info`.
  std::vector<std::string> ignored;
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
