#pragma once
#include "frame/FrameNeeds.hpp"
#include "gl/Gl.hpp"

#include <optional>
#include <string>
#include <vector>

namespace illum {

// How the G-buffer stores normals and positions: the precision knobs whose trade `illum bench`
// measures.
enum class NormalEncoding { Rgba8, Octahedral16, Rgba16f, Rgba32f };
enum class PositionEncoding {
  Rgba16f,
  Rgba32f,
  Depth24,
  Depth32
};  // Depth*: rebuilt from the depth buffer

// The G-buffer, one row per render target; the row's index is its attachment, fragment output
// location and texture unit. The FBO, the GLSL #defines and the debug-view names all come from this
// table.
struct GBufferChannel {
  std::string name;    // also the debug view that shows it
  std::string define;  // GLSL macro holding the location
  GLenum format;
  std::string contents;  // what gbuffer.frag packs into it
};

struct GBufferLayout {
  std::vector<GBufferChannel> channels;
  GLenum depthFormat = GL_DEPTH_COMPONENT32F;
  NormalEncoding normal = NormalEncoding::Octahedral16;
  PositionEncoding position = PositionEncoding::Rgba32f;
  // the albedo, specular and ambient channels hold square roots of values in [0, 1] as 16-bit unorm
  // (FrameNeeds::unitMaterials): 8 to 12 times finer than half floats for colours above 0.05
  bool unitMaterials = false;

  static GBufferLayout make(NormalEncoding normal, PositionEncoding position,
                            const FrameNeeds& needs);
  // "#define GBUFFER_ALBEDO 0\n..." and the encodings, for every shader (the variants are
  // ShaderVariants')
  std::string defines() const;
  int bytesPerPixel() const;  // colour channels and depth
  bool positionFromDepth() const {
    return position == PositionEncoding::Depth24 || position == PositionEncoding::Depth32;
  }
};

NormalEncoding parseNormalEncoding(const std::string&);  // rgba8 | oct16 | rgba16f | rgba32f
// rgba16f | rgba32f | depth24 | depth32
PositionEncoding parsePositionEncoding(const std::string&);
const char* toString(NormalEncoding);
const char* toString(PositionEncoding);
std::vector<std::string> normalEncodingNames();
std::vector<std::string> positionEncodingNames();

}  // namespace illum
