#include "common/fullscreen.glsl"

void main() { gl_Position = fullscreenTriangle(gl_VertexID); }
