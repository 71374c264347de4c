#pragma once
#include "gl/Gl.hpp"

#include <array>
#include <string>
#include <string_view>

namespace illum {

// The G-buffer, one row per render target; the row's index is its attachment, fragment output location
// and texture unit. The FBO, the GLSL #defines and the debug-view names all come from this table.
struct GBufferChannel {
  std::string_view name;      // also the debug view that shows it
  std::string_view define;    // GLSL macro holding the location
  GLenum format;
  int bytesPerPixel;
  std::string_view contents;  // what gbuffer.frag packs into it
};

inline constexpr std::array<GBufferChannel, 6> kGBufferChannels{{
    {"albedo", "GBUFFER_ALBEDO", GL_RGBA16F, 8, "rho_d.rgb, shading model"},
    {"normal", "GBUFFER_NORMAL", GL_RGBA16F, 8, "view-space n.xyz, toon bands"},
    {"specular", "GBUFFER_SPECULAR", GL_RGBA16F, 8, "rho_s.rgb, shininess"},
    {"ambient", "GBUFFER_AMBIENT", GL_RGBA16F, 8, "rho_a.rgb"},
    {"emissive", "GBUFFER_EMISSIVE", GL_RGBA16F, 8, "emissive.rgb"},
    {"position", "GBUFFER_POSITION", GL_RGBA32F, 16, "view-space p.xyz"},
}};
inline constexpr GLenum kDepthFormat = GL_DEPTH_COMPONENT32F;
inline constexpr int kDepthBytesPerPixel = 4;

// "#define GBUFFER_ALBEDO 0\n..." for every shader.
std::string gbufferDefines();
int gbufferBytesPerPixel();  // colour channels and depth

}  // namespace illum
