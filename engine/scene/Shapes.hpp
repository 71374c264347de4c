#pragma once
#include "scene/Scene.hpp"

namespace illum {

// Procedural meshes with smooth normals and texcoords, counter-clockwise from outside.
Primitive makeSphere(int rings, int segments, int material);  // unit radius, poles on y
Primitive makePlane(int divisions, int material);             // [-1, 1]^2 in xz, normal +y
Primitive makeBox(int material);                              // [-1, 1]^3, flat faces

// One shape with one material at the origin, seen by a camera on +z at `distance` looking at it.
Scene shapeScene(Primitive shape, const Material& material, float distance, float yfov = 0.6f);

}  // namespace illum
