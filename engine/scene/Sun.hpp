#pragma once
#include <glm/vec3.hpp>

namespace illum {

// The sun: a directional light whose direction turns about `axis` once per `period` seconds (from
// `sunrise` toward sunrise x axis, which must point up). At t = 0 it
// rises on the horizon toward `sunrise`; at a quarter period it is highest. Its light warms and
// fades near the horizon and is zero below it; the ambient and the sky colour follow it from day to
// night.
struct Sun {
  float period = 24.0f;                 // seconds per day
  glm::vec3 axis{1.0f, 0.0f, 0.0f};     // unit, horizontal for a sun that passes the zenith
  glm::vec3 sunrise{0.0f, 0.0f, 1.0f};  // unit, toward the sun at t = 0, perpendicular to the axis
  float intensity = 3.0f;               // at its highest
  glm::vec3 dayAmbient{0.05f, 0.06f, 0.08f};
  glm::vec3 nightAmbient{0.004f, 0.005f, 0.012f};

  struct State {
    glm::vec3 toSun;      // unit vector toward the sun
    glm::vec3 direction;  // the light's direction (= -toSun)
    glm::vec3 color;      // colour x intensity; zero below the horizon
    float elevation;      // sine of the sun's height above the horizon, in [-1, 1]
    glm::vec3 ambient;
    glm::vec3 sky;  // the background colour (linear)
  };
  State at(float seconds) const;
};

}  // namespace illum
