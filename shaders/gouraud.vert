// Gouraud shading: the model of docs/lighting.md evaluated per vertex for every light and interpolated. The vertex
// sums each light's diffuse and specular factors (Lk·k and Lk·S; pbr's three, lighting.glsl's
// pbrFactors); gouraud.frag multiplies them by the material's colours, which for an untextured
// material is the per-vertex colour exactly.
#include "common/frame.glsl"
#include "common/light_terms.glsl"
#include "common/material_params.glsl"

#ifdef FLAT
#define INTERPOLATION flat  // the provoking vertex's value over the whole triangle
#else
#define INTERPOLATION smooth
#endif

layout(location = ATTRIB_POSITION) in vec3 aPosition;
layout(location = ATTRIB_NORMAL) in vec3 aNormal;
layout(location = ATTRIB_TEXCOORD) in vec2 aTexcoord;
#ifdef HAS_TEXCOORD_1
layout(location = ATTRIB_TEXCOORD_1) in vec2 aTexcoord1;
out vec2 vTexcoord1;
#endif
#ifdef HAS_VERTEX_COLORS
layout(location = ATTRIB_COLOR) in vec4 aColor;
INTERPOLATION out vec4 vColor;  // the provoking vertex's too where the lighting is
#endif

uniform mat4 uModelView;
uniform mat3 uNormalMatrix;
uniform int uLightCount;
layout(std140, binding = BINDING_VIEW) uniform View { ViewData drawView; };

// [0]: the front side; [1]: the back side of a double-sided material, whose normal is flipped.
// pbr: vDiffuse and vSpecular are its x and z factors, vSpecularF0 its y (lighting.glsl).
INTERPOLATION out vec3 vDiffuse[2];
INTERPOLATION out vec3 vSpecular[2];
#ifdef HAS_PBR
INTERPOLATION out vec3 vSpecularF0[2];
#endif
out vec2 vTexcoord;
invariant gl_Position;

void sumLights(Surface s, out vec3 diffuse, out vec3 specular) {
  diffuse = vec3(0.0);
  specular = vec3(0.0);
  for (int i = 0; i < uLightCount; ++i) {
    Terms t = lightTerms(s, incident(lights[i], s.p));
    diffuse += t.diffuse;
    specular += t.specular;
  }
}

// One side's sums: with unit colours, the factors alone; pbr's with F0 = 0 (x and z) and F0 = 1 (y).
void sumSide(Surface s, int side) {
  sumLights(s, vDiffuse[side], vSpecular[side]);
#ifdef HAS_PBR
  vSpecularF0[side] = vec3(0.0);
  if (s.model == MODEL_PBR) {
    vec3 unused;
    s.ks = vec3(1.0);
    sumLights(s, unused, vSpecularF0[side]);
  }
#endif
}

void main() {
  vec4 p = uModelView * vec4(aPosition, 1.0);
  Surface s;
  s.p = p.xyz;
  s.n = safeNormalize(uNormalMatrix * aNormal);
  s.kd = vec3(1.0);  // unit colours: the factors alone
  s.ks = vec3(1.0);
  s.shininess = material.shading.x;
  s.model = shadingModel();
  s.toonBands = material.shading.y;
#ifdef HAS_PBR
  if (s.model == MODEL_PBR) {
    s.ks = vec3(0.0);
    s.shininess = pbrAlpha(material.alphaRoughness.y);
  }
#endif
  sumSide(s, 0);
  vDiffuse[1] = vec3(0.0);
  vSpecular[1] = vec3(0.0);
#ifdef HAS_PBR
  vSpecularF0[1] = vec3(0.0);
#endif
  if (doubleSided()) {
    s.n = -s.n;
    sumSide(s, 1);
  }
  vTexcoord = aTexcoord;
#ifdef HAS_TEXCOORD_1
  vTexcoord1 = aTexcoord1;
#endif
#ifdef HAS_VERTEX_COLORS
  vColor = aColor;
#endif
  gl_Position = drawView.projection * p;
}
