#pragma once
#include "gl/Gl.hpp"

#include <optional>
#include <string>
#include <vector>

namespace illum {

struct Scene;

// How the G-buffer stores normals and positions: the precision knobs whose trade `illum bench`
// measures.
enum class NormalEncoding { Rgba8, Octahedral16, Rgba16f, Rgba32f };
enum class PositionEncoding {
  Rgba16f,
  Rgba32f,
  Depth24,
  Depth32
};  // Depth*: rebuilt from the depth buffer

// What the scene uses: a G-buffer channel nothing reads is left out, and the shaders are compiled
// only for the shading models and light types present (the reasons go to `illum info`).
struct FrameNeeds {
  bool specular = true;      // some material has a non-zero specular colour
  bool ambient = true;       // some material's rho_a differs from rho_d (extras.illum.ka)
  bool emissive = true;      // some material emits
  unsigned models = 7;       // bit MODEL_*: the shading models in use
  unsigned lightTypes = 7;   // bit LIGHT_*: the light types in the scene
  bool normalMaps = true;    // some primitive has a normal map and the tangents to orient it
  bool vertexColors = true;  // some primitive has COLOR_0
  bool texcoords1 = true;    // some primitive has TEXCOORD_1 (kept only where a material reads it)
  bool textureTransforms = true;  // some material's texture has a KHR_texture_transform
  bool transparent = true;  // some primitive's material is BLEND: a TransparentPass, not a layout
                            // matter (so the full layout keeps the scene's)
  std::vector<std::string> reasons;
  // `modelOverride`: --model, which replaces every material's model.
  static FrameNeeds of(const Scene& scene, std::optional<int> modelOverride = std::nullopt);
  static FrameNeeds all();
};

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
  NormalEncoding normal = NormalEncoding::Rgba16f;
  PositionEncoding position = PositionEncoding::Rgba32f;

  unsigned models = 7, lightTypes = 7;  // the shader variants (FrameNeeds)
  bool normalMaps = true, vertexColors = true, texcoords1 = true, textureTransforms = true;

  static GBufferLayout make(NormalEncoding normal, PositionEncoding position,
                            const FrameNeeds& needs);
  // "#define GBUFFER_ALBEDO 0\n..." and the encodings, for every shader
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
