#pragma once

namespace illum::bench {

// The floor of the lighting loops on this machine: ns per Blinn-Phong pixel-light pair with the
// light in registers and no memory traffic (shaders/pair_floor.comp), over a frame of this size.
// Every technique's lighting pass is reported against it. Needs a current GL context.
double pairFloorNs(int width, int height);

}  // namespace illum::bench
