// The depth-only fragment stage (shadow maps): no colour and no material, except in an alpha-mask
// draw (ALPHA_MASK), which discards what the material's alpha test drops.
#ifdef ALPHA_MASK
#include "common/material_base.glsl"
#include "common/mesh_fragment.glsl"
#endif

void main() {
#ifdef ALPHA_MASK
  if (!kept(baseColor(meshFragment()))) discard;
#endif
}
