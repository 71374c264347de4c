// Shared by every pass that draws the scene's meshes, so they all rasterise the same pixels.
#include "common/frame.glsl"

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexcoord;

uniform mat4 uModelView;
uniform mat3 uNormalMatrix;  // transpose(inverse(mat3(modelView)))

out vec3 vPosition;  // view space
out vec3 vNormal;    // view space, not normalised (interpolation)
out vec2 vTexcoord;
invariant gl_Position;

void main() {
  vec4 p = uModelView * vec4(aPosition, 1.0);
  vPosition = p.xyz;
  vNormal = uNormalMatrix * aNormal;
  vTexcoord = aTexcoord;
  gl_Position = frame.projection * p;
}
