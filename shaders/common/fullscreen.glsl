// One triangle that covers the viewport, at the far plane (depth 1): with the depth test GREATER against
// the G-buffer depth it reaches exactly the pixels that hold geometry.
vec4 fullscreenTriangle(int vertexId) {
  vec2 corner = vec2((vertexId << 1) & 2, vertexId & 2);
  return vec4(corner * 2.0 - 1.0, 1.0, 1.0);
}
