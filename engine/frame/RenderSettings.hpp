#pragma once
#include "frame/GBufferLayout.hpp"
#include "gl/Gl.hpp"
#include "scene/Material.hpp"

#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

namespace illum {

enum class RenderPath { Deferred, Forward, Gouraud, GouraudFlat };
enum class View {
  Final,
  Albedo,
  Normal,
  Depth,
  Position,
  Material,
  Ambient,
  Diffuse,
  Specular,
  Shadows,  // the first casting light's visibility, coloured by the map (cascade) each pixel uses
  ShadowMaps,  // the shadow maps' depths, every layer side by side
  LightCount
};
enum class ToneMap { Clamp, Reinhard, Aces, PbrNeutral };  // TONE_MAP in tonemap.frag
// A post-process anti-aliasing filter over the tone-mapped image (EdgeFilterPass).
enum class EdgeFilter { None, Fxaa };
// How the deferred path applies its lights: light volumes, one fullscreen pass over every light, or
// tiles with per-tile light lists (a compute pass). Auto, the default, picks volumes for a few
// lights and tiles for many (lightingFor, render/FramePaths.hpp).
enum class Lighting { Auto, Volumes, Fullscreen, Tiled, Clustered };

// How shadow maps approximate a casting light's visibility (docs/lighting.md, "Shadows"): the
// knobs whose trade `illum bench` measures.
struct ShadowSettings {
  bool enabled = true;        // --shadows off: no light casts, whatever the scene says
  int resolution = 1024;      // texels a side of every map
  int pcf = 1;                // filter kernel side, 1, 3 or 5: k x k bilinear depth compares
  int cascades = 4;           // per directional light, 1 to 4
  float split = 0.75f;        // where cascades split: 0 evenly in depth, 1 logarithmically
  float slopeBias = 1.5f;     // depth bias while the maps render: glPolygonOffset factor ...
  float constantBias = 1.0f;  // ... and units
  float normalOffset = 1.5f;  // the lookup moves this many map texels along the surface normal
  bool operator==(const ShadowSettings&) const = default;
};

inline constexpr GLenum kHdrAuto = 0;

// Everything `illum render` can change about a frame; the defaults are the engine's defaults.
struct RenderSettings {
  int width = 1280, height = 720;
  RenderPath path = RenderPath::Deferred;
  Lighting lighting = Lighting::Auto;
  std::optional<ShadingModel> model;  // overrides every material's model
  View view = View::Final;
  float exposure = 1.0f;
  // --exposure auto: the exposure that brings the frame's log-average luminance to `exposureKey`
  // (ExposurePass) replaces `exposure`; the viewer's adapts to it over time
  bool autoExposure = false;
  float exposureKey = 0.18f;
  ToneMap tonemap = ToneMap::Clamp;
  std::optional<glm::vec3> ambient;  // overrides the scene's ambient
  float cutoff = 1.0f / 256.0f;      // tau: light volumes end where I·max(c)/d^2 falls to it
  bool toonSpecular = true;
  // the HDR accumulation target: GL_RGBA16F, GL_RGBA32F, GL_R11F_G11F_B10F, or kHdrAuto: RGBA16F,
  // or RGBA32F where light volumes add more than one light into it (frameSettings, FramePaths.hpp)
  GLenum hdrFormat = kHdrAuto;
  // octahedral 16-bit: as exact as 32-bit floats (docs/benchmarks.md) in half a half float's bytes
  NormalEncoding normals = NormalEncoding::Octahedral16;
  PositionEncoding positions = PositionEncoding::Rgba32f;
  bool fullGBuffer = false;       // every channel, even those the scene's materials never read
  bool modelViewNormals = false;  // the wrong normal transform, for the report's picture only
  bool thumbnails = false;        // the viewer's strip of G-buffer channels (ThumbnailPass)
  ShadowSettings shadows;
  // K: each pixel the mean of the radiance at the centres of K x K sub-pixels (the frame runs at
  // K times the size; SupersamplePass resolves it); 1: one sample a pixel
  int supersample = 1;
  // an edge filter after the tone map: blends across the edges it finds, at a pass's cost
  EdgeFilter edgeFilter = EdgeFilter::None;
  // material textures filtered with up to this many anisotropic samples: sharp at grazing angles
  // (1: isotropic, the glTF sampler alone)
  int anisotropy = 1;
  // sRGB textures (base colour, emissive): the GPU's decode only where it measures exact
  // (gpuDecodesSrgbExactly), else decoded on the CPU into RGBA16F; `gpuSrgbDecode` takes the GPU's
  // whatever its error (half the memory; for the bench's comparison). Fixed for a renderer's life.
  bool gpuSrgbDecode = false;

  bool gbufferView() const;  // a view that shows a G-buffer channel, so needs the deferred path
  // whether the frame runs the edge filter: on the radiance views only, as supersampling
  bool edgeFiltered() const { return edgeFilter != EdgeFilter::None && !gbufferView(); }
  bool operator==(const RenderSettings&) const = default;
};

RenderPath parsePath(const std::string&);
View parseView(const std::string&);
ToneMap parseToneMap(const std::string&);
EdgeFilter parseEdgeFilter(const std::string&);
Lighting parseLighting(const std::string&);
GLenum parseHdrFormat(const std::string&);  // rgba16f | rgba32f | r11g11b10f
const char* hdrFormatName(GLenum);
const char* toString(RenderPath);
const char* toString(View);
const char* toString(ToneMap);
const char* toString(EdgeFilter);
const char* toString(Lighting);
// What each option accepts, in order (the viewer's choices).
std::vector<std::string> pathNames();
std::vector<std::string> viewNames();
std::vector<std::string> toneMapNames();
std::vector<std::string> edgeFilterNames();
std::vector<std::string> lightingNames();
std::vector<std::string> hdrFormatNames();

}  // namespace illum
