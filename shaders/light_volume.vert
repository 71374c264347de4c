// One instance per light: a fullscreen triangle (directional), a sphere (point, wide spot) or a cone (spot)
// that encloses every point the light reaches, so the fragment cost follows the pixels it covers.
#include "common/frame.glsl"
#include "common/fullscreen.glsl"

layout(location = 0) in vec3 aPosition;  // unit sphere, or unit cone (apex at 0, axis +z, base at z = 1)

uniform int uLightBase;
uniform int uVolume;

flat out int vLight;

void main() {
  vLight = uLightBase + gl_InstanceID;
  GpuLight light = lights[vLight];
  if (uVolume == VOLUME_FULLSCREEN) {
    gl_Position = fullscreenTriangle(gl_VertexID);
    return;
  }
  float range = light.positionRange.w;
  vec3 p;
  if (uVolume == VOLUME_SPHERE) {
    p = light.positionRange.xyz + aPosition * range;
  } else {
    vec3 axis = light.directionType.xyz;
    vec3 helper = abs(axis.z) < 0.9 ? vec3(0, 0, 1) : vec3(1, 0, 0);
    vec3 u = normalize(cross(axis, helper));
    vec3 v = cross(axis, u);
    float radius = light.spot.w;  // tan(outer): the base radius at unit height
    p = light.positionRange.xyz + range * (aPosition.z * axis + radius * (aPosition.x * u + aPosition.y * v));
  }
  gl_Position = frame.projection * vec4(p, 1.0);
}
