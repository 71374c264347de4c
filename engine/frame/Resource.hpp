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
// the depth array of every shadow map, and a GpuShadowMap per layer (ShadowPass)
inline const std::string kShadowMaps = "shadowMaps";
inline const std::string kShadowViews = "shadowMaps.views";
inline const std::string kDepth = "depth";
inline const std::string kHdr = "hdr";  // linear radiance
// the radiance at the output's size, where --supersample K renders K x K sub-pixels to a pixel
inline const std::string kHdrResolved = "hdr.resolved";
// the radiance the tone map reads, and an EXR holds
inline const std::string& hdrOutput(int supersample) {
  return supersample > 1 ? kHdrResolved : kHdr;
}
// --exposure auto: the exposure the tone map applies, kept from frame to frame (ExposurePass reads
// the last frame's to adapt)
inline const std::string kExposure = "exposure";
inline const std::string kLdr = "ldr";  // 8-bit sRGB, what a PNG holds
// the 8-bit image after an edge filter (--edge-filter)
inline const std::string kLdrFiltered = "ldr.filtered";
inline const std::string& ldrOutput(bool edgeFiltered) {
  return edgeFiltered ? kLdrFiltered : kLdr;
}
inline const std::string kThumbnails = "thumbnails";  // the viewer's G-buffer strip (ThumbnailPass)
inline std::string gbuffer(const std::string& channel) { return "gbuffer." + channel; }
}  // namespace resource

// A texture's size and shape: a fraction of the output's size (the default: all of it), or a fixed
// size (a shadow map's); one 2D image, or an array of layers or of cube maps.
struct Extent {
  double scale = 1.0;         // of the output's size, unless `width` is set
  int width = 0, height = 0;  // fixed, where width > 0
  int layers = 0;             // 0: a 2D texture; else array layers, or cube maps with `cube`
  bool cube = false;          // each layer a cube map of 6 faces

  static Extent fraction(double scale) { return {scale, 0, 0, 0, false}; }
  static Extent fixed(int width, int height, int layers = 0, bool cube = false) {
    return {1.0, width, height, layers, cube};
  }
  int widthAt(int outputWidth) const;    // at least 1
  int heightAt(int outputHeight) const;  // at least 1
  std::size_t images() const { return layers == 0 ? 1 : std::size_t(layers) * (cube ? 6 : 1); }
  std::string describe() const;  // "output", "1/2 output", "2048x2048x4", "512x512 cube x2"
  bool operator==(const Extent&) const = default;
};

// What a resource is: a texture (the output's size unless its extent says otherwise), a buffer of a
// fixed size, imported (owned outside the frame, there before the first pass), or data: a value
// one pass publishes for later ones (the frame's blackboard: FrameContext::publish and data), which
// takes no GPU memory.
struct ResourceDesc {
  enum class Kind { Texture, Buffer, Imported, Data };
  Kind kind = Kind::Texture;
  GLenum format = 0;      // Texture: colour or depth (GL_DEPTH_COMPONENT*)
  std::size_t bytes = 0;  // Buffer; Imported: what it costs outside the frame
  Extent extent{};        // Texture

  // GPU memory at a width x height output.
  std::size_t size(int width, int height) const;
  bool operator==(const ResourceDesc&) const = default;
};

int bytesPerTexel(GLenum format);

}  // namespace illum
