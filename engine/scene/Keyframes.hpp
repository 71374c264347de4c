#pragma once
#include <string>
#include <vector>

namespace illum {

// glTF animation samplers and channels (docs/lighting.md, "Animation").
enum class Interpolation { Step, Linear, CubicSpline };
enum class ChannelPath { Translation, Rotation, Scale, Weights };

// Keyframes: `times` strictly increasing and finite (checked when loaded); `values` holds `width`
// floats per key, three keys' worth (in-tangent, value, out-tangent) for CUBICSPLINE.
struct Sampler {
  std::vector<float> times, values;
  int width = 0;
  Interpolation interpolation = Interpolation::Linear;

  // The value at time t (clamped to the keys), `width` floats into `out`. Rotations (`rotation`)
  // go by normalised slerp along the shorter arc for LINEAR and are normalised for CUBICSPLINE.
  void sample(double t, bool rotation, double* out) const;
};

struct Channel {
  int sampler = 0;
  int node = 0;  // Hierarchy::nodes
  ChannelPath path = ChannelPath::Translation;
};

// One glTF animation. It repeats over its duration, from t = 0.
struct Clip {
  std::string name;
  std::vector<Sampler> samplers;
  std::vector<Channel> channels;
  double duration = 0.0;  // the largest input time of its samplers
};

}  // namespace illum
