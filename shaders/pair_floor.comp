// The floor of the lighting loops (`illum bench`): one Blinn-Phong pair per light, docs/lighting.md's
// point light and model exactly as the passes call them (incidentPunctual, shade), with the light in
// registers and no memory traffic but one write per pixel. Compiled with HAS_BLINN_PHONG and
// HAS_POINT, the variant a scene of point lights over Blinn-Phong materials gets.
#include "common/lighting.glsl"

layout(local_size_x = 64) in;
layout(std430, binding = 0) writeonly buffer Sums { vec4 sums[]; };
uniform int uLights;
uniform int uWidth;

void main() {
  const uint i = gl_GlobalInvocationID.x;
  Surface s;
  s.p = vec3(float(i % uint(uWidth)) * 0.01 - 6.0, float(i / uint(uWidth)) * 0.01 - 4.0, -8.0);
  s.n = normalize(vec3(0.1, 0.3, 1.0));
  s.kd = vec3(0.6);
  s.ks = vec3(0.3);
  s.ka = vec3(0.0);
  s.emissive = vec3(0.0);
  s.shininess = 32.0;
  s.model = MODEL_BLINN_PHONG;
  s.toonBands = 4.0;
  vec3 sum = vec3(0.0);
  for (int k = 0; k < uLights; ++k) {
    // each light elsewhere, from its index alone: nothing for the compiler to hoist, nothing loaded
    const float f = float(k);
    GpuLight light;
    light.positionRange = vec4(vec3(-5.0, 1.0, -6.0) + f * vec3(0.037, 0.011, 0.001), 12.0);
    light.directionType = vec4(0.0, 0.0, -1.0, float(LIGHT_POINT));
    light.radiance = vec4(1.0, 0.9, 0.8, -1.0);
    light.spot = vec4(0.0);
    const Terms t = shade(s, incidentPunctual(light, s.p), false);
    sum += t.diffuse + t.specular;
  }
  sums[i] = vec4(sum, 1.0);
}
