#pragma once
#include <cstdint>
#include <string>

namespace illum {

// What one scene may cost, checked before anything is allocated, so a hostile file of a few hundred
// bytes fails in milliseconds instead of taking the machine's memory or time. docs/usage.md's
// Limits table lists each bound; messages name the bound that was crossed.
namespace limits {
inline constexpr std::uint64_t kFileBytes = std::uint64_t{1} << 31;   // any one file read
inline constexpr std::uint64_t kSceneBytes = std::uint64_t{1} << 32;  // all files one scene reads
inline constexpr std::uint64_t kSceneFileBytes = 64u << 20;           // a .scene.json
inline constexpr std::uint64_t kJsonBytes = 256u << 20;               // the JSON of a .gltf or .glb
inline constexpr int kJsonDepth = 64;                                 // nesting of any JSON text
inline constexpr std::uint64_t kVertices = 1u << 24;                  // vertices stored, all meshes
inline constexpr std::uint64_t kTriangles = 1u << 24;  // triangles stored, all meshes
// triangles drawn a frame, all instances
inline constexpr std::uint64_t kDrawnTriangles = 1u << 26;
inline constexpr std::uint64_t kInstances = 1u << 20;  // mesh instances
inline constexpr std::uint64_t kLights = 1u << 16;     // lights, fixed and generated
inline constexpr std::uint64_t kTextureSide = 16384;   // texels along one side of an image
inline constexpr std::uint64_t kTexels = 1u << 28;     // texels of all images (1 GiB as RGBA8)
// Accessors with no bufferView are zeros (glTF 3.6.2.3) that no file pays for: what they expand
// to, as 32-bit components, all meshes.
inline constexpr std::uint64_t kZeroFilledBytes = 64u << 20;
inline constexpr std::uint64_t kJoints = 1024;         // joints of one skin
inline constexpr std::uint64_t kMorphTargets = 256;    // morph targets of one mesh
inline constexpr std::uint64_t kKeyframes = 1u << 24;  // keyframe values (floats), all animations
// morph target deltas stored, vertices x targets, all meshes
inline constexpr std::uint64_t kMorphVertices = 1u << 24;
}  // namespace limits

// The running totals of one scene load, each charged before the thing it counts is allocated.
class SceneBudget {
public:
  // Adds `amount` to `total`, or throws an Error naming `what`, the amount and the bound.
  static void charge(std::uint64_t& total, std::uint64_t amount, std::uint64_t limit,
                     const std::string& what);
  void bytes(std::uint64_t n, const std::string& what) {
    charge(bytes_, n, limits::kSceneBytes, what);
  }
  void vertices(std::uint64_t n, const std::string& what) {
    charge(vertices_, n, limits::kVertices, what);
  }
  void triangles(std::uint64_t n, const std::string& what) {
    charge(triangles_, n, limits::kTriangles, what);
  }
  void texels(std::uint64_t n, const std::string& what) {
    charge(texels_, n, limits::kTexels, what);
  }
  void zeroFilled(std::uint64_t n, const std::string& what) {
    charge(zeroFilled_, n, limits::kZeroFilledBytes, what);
  }
  void keyframes(std::uint64_t n, const std::string& what) {
    charge(keyframes_, n, limits::kKeyframes, what);
  }
  void morphVertices(std::uint64_t n, const std::string& what) {
    charge(morphVertices_, n, limits::kMorphVertices, what);
  }

private:
  std::uint64_t bytes_ = 0, vertices_ = 0, triangles_ = 0, texels_ = 0, zeroFilled_ = 0,
                keyframes_ = 0, morphVertices_ = 0;
};

struct Scene;
// The bounds that need the whole scene: instances, lights and the triangles drawn a frame.
void checkSceneCost(const Scene& scene);

}  // namespace illum
