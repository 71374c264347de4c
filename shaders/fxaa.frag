// FXAA, after Lottes (FXAA 3.11, 2011), its "quality" form (EdgeFilterPass): where the perceptual luma of a
// pixel's neighbourhood has contrast, it finds the edge's direction, walks along the edge both ways
// to its ends, and moves the pixel's sample across the edge by how near it lies to the end that
// bends toward it; a sub-pixel term softens features thinner than a pixel. It reads the tone-mapped
// sRGB image, where luma steps are the steps the eye sees.
#include "shared/bindings.h"

layout(binding = UNIT_LDR) uniform sampler2D uImage;  // bilinear, clamped to the edge

layout(location = 0) out vec4 outColor;

const float kAbsoluteContrast = 0.0312;  // no edge below this luma range ...
const float kRelativeContrast = 0.125;   // ... or below this share of the brightest neighbour
const float kSubpixel = 0.75;            // how much of a sub-pixel feature is blended away
// the walk's steps along the edge, in pixels: fine near the pixel, coarser beyond
const int kSteps = 10;
const float kStep[kSteps] = float[](1.0, 1.0, 1.0, 1.0, 1.5, 2.0, 2.0, 2.0, 4.0, 8.0);

float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
float lumaAt(vec2 uv) { return luma(textureLod(uImage, uv, 0.0).rgb); }

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(uImage, 0) - 1;
  vec2 texel = 1.0 / vec2(last + 1);
  vec4 centre = texelFetch(uImage, p, 0);
  // neighbours clamped to the image, as the bilinear sampler is
  float m = luma(centre.rgb);
  float n = luma(texelFetch(uImage, min(p + ivec2(0, 1), last), 0).rgb);
  float s = luma(texelFetch(uImage, max(p - ivec2(0, 1), ivec2(0)), 0).rgb);
  float e = luma(texelFetch(uImage, min(p + ivec2(1, 0), last), 0).rgb);
  float w = luma(texelFetch(uImage, max(p - ivec2(1, 0), ivec2(0)), 0).rgb);
  float hi = max(m, max(max(n, s), max(e, w)));
  float lo = min(m, min(min(n, s), min(e, w)));
  float range = hi - lo;
  if (range < max(kAbsoluteContrast, hi * kRelativeContrast)) {
    outColor = vec4(centre.rgb, 1.0);
    return;
  }
  float ne = luma(texelFetch(uImage, clamp(p + ivec2(1, 1), ivec2(0), last), 0).rgb);
  float nw = luma(texelFetch(uImage, clamp(p + ivec2(-1, 1), ivec2(0), last), 0).rgb);
  float se = luma(texelFetch(uImage, clamp(p + ivec2(1, -1), ivec2(0), last), 0).rgb);
  float sw = luma(texelFetch(uImage, clamp(p + ivec2(-1, -1), ivec2(0), last), 0).rgb);

  // sub-pixel: how far the pixel stands out of its 3x3 neighbourhood's low-pass
  float lowPass = (2.0 * (n + s + e + w) + ne + nw + se + sw) / 12.0;
  float subpixel = smoothstep(0.0, 1.0, clamp(abs(lowPass - m) / range, 0.0, 1.0));
  subpixel = subpixel * subpixel * kSubpixel;

  // the edge runs along the axis whose second differences across it are the larger
  float acrossRows = 2.0 * abs(n + s - 2.0 * m) + abs(ne + se - 2.0 * e) + abs(nw + sw - 2.0 * w);
  float acrossColumns = 2.0 * abs(e + w - 2.0 * m) + abs(ne + nw - 2.0 * n) + abs(se + sw - 2.0 * s);
  bool horizontal = acrossRows >= acrossColumns;
  // the neighbour across the edge: on the side of the steeper step
  float positive = horizontal ? n : e, negative = horizontal ? s : w;
  bool towardPositive = abs(positive - m) >= abs(negative - m);
  float opposite = towardPositive ? positive : negative;
  float gradient = abs(opposite - m);
  float across = (horizontal ? texel.y : texel.x) * (towardPositive ? 1.0 : -1.0);
  vec2 along = horizontal ? vec2(texel.x, 0.0) : vec2(0.0, texel.y);

  // walk the seam between the pixel and that neighbour until its luma leaves the edge's
  vec2 uv = gl_FragCoord.xy * texel;
  vec2 seam = uv + (horizontal ? vec2(0.0, 0.5 * across) : vec2(0.5 * across, 0.0));
  float edgeLuma = 0.5 * (m + opposite), leaves = 0.25 * gradient;
  vec2 forward = seam + along, backward = seam - along;
  float forwardDelta = lumaAt(forward) - edgeLuma, backwardDelta = lumaAt(backward) - edgeLuma;
  bool forwardEnd = abs(forwardDelta) >= leaves, backwardEnd = abs(backwardDelta) >= leaves;
  for (int i = 1; i < kSteps && !(forwardEnd && backwardEnd); ++i) {
    if (!forwardEnd) {
      forward += along * kStep[i];
      forwardDelta = lumaAt(forward) - edgeLuma;
      forwardEnd = abs(forwardDelta) >= leaves;
    }
    if (!backwardEnd) {
      backward -= along * kStep[i];
      backwardDelta = lumaAt(backward) - edgeLuma;
      backwardEnd = abs(backwardDelta) >= leaves;
    }
  }
  float toForward = horizontal ? forward.x - uv.x : forward.y - uv.y;
  float toBackward = horizontal ? uv.x - backward.x : uv.y - backward.y;
  bool forwardNearer = toForward < toBackward;
  float nearest = min(toForward, toBackward);
  // blend only where the edge ends, nearer, on the far side of the edge's luma from this pixel:
  // the staircase's step this pixel belongs to rises there
  bool endDarker = (forwardNearer ? forwardDelta : backwardDelta) < 0.0;
  float edgeBlend =
      ((m - edgeLuma) < 0.0) != endDarker ? 0.5 - nearest / (toForward + toBackward) : 0.0;
  float offset = max(edgeBlend, subpixel) * across;
  vec2 moved = uv + (horizontal ? vec2(0.0, offset) : vec2(offset, 0.0));
  outColor = vec4(textureLod(uImage, moved, 0.0).rgb, 1.0);
}
