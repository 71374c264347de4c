#pragma once
#include "scene/Scene.hpp"

namespace illum {

// Procedural meshes with smooth normals and texcoords, counter-clockwise from outside.
Primitive makeSphere(int rings, int segments, int material);  // unit radius, poles on y
Primitive makePlane(int divisions, int material);              // [-1, 1]^2 in xz, normal +y
Primitive makeBox(int material);                                // [-1, 1]^3, flat faces

}  // namespace illum
