#pragma once
#include "gl/Gl.hpp"

#include <cstddef>
#include <string>

namespace illum {

// The names of the frame's resources. G-buffer channels are "gbuffer." + their layout name.
namespace resource {
inline const std::string kScene = "scene";  // imported: the scene's meshes and textures (GpuScene)
inline const std::string kLights =
    "lights";  // imported: the light list, uploaded before the passes (LightList)
inline const std::string kLightBins = "lightBins";  // per screen tile or cluster (LightBinPass)
// data: the LightBins shape of lightBins, for the passes that read it
inline const std::string kLightBinShape = "lightBins.shape";
inline const std::string kDepth = "depth";
inline const std::string kHdr = "hdr";                // linear radiance
inline const std::string kLdr = "ldr";                // 8-bit sRGB, what a PNG holds
inline const std::string kThumbnails = "thumbnails";  // the viewer's G-buffer strip (ThumbnailPass)
inline std::string gbuffer(const std::string& channel) { return "gbuffer." + channel; }
}  // namespace resource

// What a resource is: a texture the size of the output, a buffer of a fixed size, imported (owned
// outside the frame, there before the first pass), or data: a value one pass publishes for later
// ones (the frame's blackboard: FrameContext::publish and data), which takes no GPU memory.
struct ResourceDesc {
  enum class Kind { Texture, Buffer, Imported, Data };
  Kind kind = Kind::Texture;
  GLenum format = 0;      // Texture
  std::size_t bytes = 0;  // Buffer; Imported: what it costs outside the frame

  // GPU memory at a width x height output.
  std::size_t size(int width, int height) const;
};

int bytesPerTexel(GLenum format);

}  // namespace illum
