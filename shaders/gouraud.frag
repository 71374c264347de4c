// Gouraud shading, the fragment half: the interpolated light factors times the material's colours.
#include "common/frame.glsl"
// Per-vertex shading has no texel for a normal map to perturb (docs/lighting.md).
#undef HAS_NORMAL_MAPS
#include "common/material.glsl"
#include "common/light_terms.glsl"

#ifdef FLAT
#define INTERPOLATION flat
#else
#define INTERPOLATION smooth
#endif

INTERPOLATION in vec3 vDiffuse[2];
INTERPOLATION in vec3 vSpecular[2];
#ifdef HAS_PBR
INTERPOLATION in vec3 vSpecularF0[2];
#endif
in vec2 vTexcoord;
#ifdef HAS_TEXCOORD_1
in vec2 vTexcoord1;
#endif
#ifdef HAS_VERTEX_COLORS
INTERPOLATION in vec4 vColor;
#endif

layout(location = 0) out vec4 outRadiance;

void main() {
  // Only the material's colours are used: the position and normal did their work per vertex.
  MeshFragment f;
  f.p = vec3(0.0);
  f.normal = vec3(0.0, 0.0, 1.0);
  f.uv = vTexcoord;
#ifdef HAS_TEXCOORD_1
  f.uv1 = vTexcoord1;
#endif
#ifdef HAS_VERTEX_COLORS
  f.color = vertexColors() ? vColor : vec4(1.0);
#else
  f.color = vec4(1.0);
#endif
  Surface s;
  if (!materialSurface(f, s)) discard;
  int side = (doubleSided() && !gl_FrontFacing) ? 1 : 0;
  // the vertices' unit-colour terms times this fragment's colours
  Terms t = Terms(s.kd * vDiffuse[side], s.ks * vSpecular[side]);
#ifdef HAS_PBR
  if (s.model == MODEL_PBR)  // c_diff (1 - F0) x, F0 y + (1 - F0) z
    t = Terms(s.kd * (1.0 - s.ks) * vDiffuse[side],
              s.ks * vSpecularF0[side] + (1.0 - s.ks) * vSpecular[side]);
#endif
  vec3 radiance = unlitRadiance(s) + weighted(t);
  outRadiance = vec4(radiance, 1.0);
}
