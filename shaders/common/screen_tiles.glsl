// Screen rectangles as view-space frusta, for the passes that bound lights by screen tiles
// (LightBinPass, TiledLightingPass). Symmetric projections only: the view rays come from the
// half-angle tangents.
uniform vec2 uSize;        // the output, in pixels
uniform vec2 uTanHalfFov;  // tan(fov / 2) horizontally and vertically

vec3 viewRay(vec2 pixel) {  // through a pixel corner, to depth 1 along -z
  vec2 ndc = pixel / uSize * 2.0 - 1.0;
  return vec3(ndc * uTanHalfFov, -1.0);
}

// The rays through the corners of the pixel rectangle [lo, hi], counter-clockwise.
void cornerRays(vec2 lo, vec2 hi, out vec3 rays[4]) {
  rays = vec3[4](viewRay(lo), viewRay(vec2(hi.x, lo.y)), viewRay(hi), viewRay(vec2(lo.x, hi.y)));
}

// The four side planes through the eye and two neighbouring corner rays, normals pointing in.
void sidePlanes(vec3 rays[4], out vec3 planes[4]) {
  for (int k = 0; k < 4; ++k) planes[k] = normalize(cross(rays[(k + 1) % 4], rays[k]));
}

// Whether a sphere (centre, radius) reaches the inner side of all four planes.
bool withinPlanes(vec4 sphere, vec3 planes[4]) {
  bool inside = true;
  for (int k = 0; k < 4; ++k) inside = inside && dot(planes[k], sphere.xyz) >= -sphere.w;
  return inside;
}
