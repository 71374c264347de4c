#pragma once
// The scenes, materials and lights the GL tests share: a plane facing the camera at the origin
// (which looks down -z with an identity transform, so view space = world space) and what lights it.
#include "scene/Scene.hpp"

#include <optional>

namespace illum::test {

constexpr float kPlaneDistance = 4.0f;  // the plane of litPlane() lies at z = -kPlaneDistance

// A diffuse and specular Phong material (kd 0.6, 0.5, 0.4; ks 0.5; shininess 24), no emission.
Material shinyMaterial();
// shinyMaterial() with a faint emission (0.01, 0, 0.02), so the emissive term is in the image too.
Material glowingMaterial();

// A square plane at z = -distance facing +z, toward the camera. Large enough to fill the view.
Scene facingPlane(const Material& material, float distance,
                  float halfSize = 0.0f);  // 0: 50 x distance

PointLight pointLight(glm::vec3 position, float intensity,
                      std::optional<float> range = std::nullopt);
DirectionalLight directionalLight(glm::vec3 direction, float intensity);
// A spot just in front of the camera, at (0, 0, -1), aimed at the plane a little right of and above
// its centre (along (0.2, 0.1, -1)).
SpotLight spotLight(float inner, float outer, float exponent, float intensity, float range);

// One light of each type (LIGHT_DIRECTIONAL, LIGHT_POINT, LIGHT_SPOT) that lights the plane at
// kPlaneDistance off-centre: the point light at (0.8, 0.5, -2.5), a spot from (0, 0, -1), a sun
// from the upper right.
Light standardLight(int type);

// Thin poles (boxes 0.06 wide, 0.4 apart, 3 to 6 units away) before a wall 20 units away, with 96
// short-range point and spot lights among them and in front of the wall: a depth discontinuity in
// every 16-pixel tile at 200 x 120.
Scene polesBeforeAWall();

// facingPlane(material, kPlaneDistance) lit by standardLight(LIGHT_POINT).
Scene litPlane(const Material& material = shinyMaterial());

}  // namespace illum::test
