#pragma once

namespace illum {

// Whether this context's GPU decodes sRGB textures as docs/lighting.md asks: every one of the 256
// byte values within 1e-3 relative of the exact curve (Mesa llvmpipe's is up to 2.5% off for dark
// texels). Measured once per renderer (GL_RENDERER) and process by a compute shader reading a
// GL_SRGB8_ALPHA8 texture of every byte.
bool gpuDecodesSrgbExactly();

}  // namespace illum
