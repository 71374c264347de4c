// Shared by every pass that draws the scene's meshes, so they all rasterise the same pixels.
#include "common/frame.glsl"
#include "shared/draw_data.h"

layout(location = ATTRIB_POSITION) in vec3 aPosition;
layout(location = ATTRIB_NORMAL) in vec3 aNormal;
layout(location = ATTRIB_TEXCOORD) in vec2 aTexcoord;
#ifdef HAS_TEXCOORD_1
layout(location = ATTRIB_TEXCOORD_1) in vec2 aTexcoord1;
out vec2 vTexcoord1;
#endif
#ifdef HAS_VERTEX_COLORS
layout(location = ATTRIB_COLOR) in vec4 aColor;
out vec4 vColor;
#endif
#ifdef HAS_NORMAL_MAPS
layout(location = ATTRIB_TANGENT) in vec4 aTangent;
out vec3 vLocalNormal;  // the tangent frame is built per fragment, in the node's space
out vec4 vLocalTangent;
#endif

uniform mat4 uModelView;
uniform mat3 uNormalMatrix;  // transpose(inverse(mat3(modelView)))
layout(std140, binding = BINDING_VIEW) uniform View { ViewData drawView; };  // the pass's

out vec3 vPosition;  // view space
out vec3 vNormal;    // view space, not normalised (interpolation)
out vec2 vTexcoord;
invariant gl_Position;

void main() {
  vec4 p = uModelView * vec4(aPosition, 1.0);
  vPosition = p.xyz;
  vNormal = uNormalMatrix * aNormal;
  vTexcoord = aTexcoord;
#ifdef HAS_TEXCOORD_1
  vTexcoord1 = aTexcoord1;
#endif
#ifdef HAS_VERTEX_COLORS
  vColor = aColor;
#endif
#ifdef HAS_NORMAL_MAPS
  vLocalNormal = aNormal;
  vLocalTangent = aTangent;
#endif
  gl_Position = drawView.projection * p;
}
