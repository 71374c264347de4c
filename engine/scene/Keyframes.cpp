#include "scene/Keyframes.hpp"

#include <algorithm>
#include <cmath>

namespace illum {

namespace {

// Unit quaternion (x, y, z, w as glTF stores them) in place; a zero one becomes the identity.
void normaliseQuaternion(double* q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(n > 0.0) || !std::isfinite(n)) {
    q[0] = q[1] = q[2] = 0.0, q[3] = 1.0;
    return;
  }
  for (int i = 0; i < 4; ++i) q[i] /= n;
}

// Spherical interpolation along the shorter arc; nearly equal ends interpolate linearly, where
// slerp's 1 / sin(angle) loses its precision.
void slerp(const float* a, const float* b, double s, double* out) {
  double qa[4], qb[4];
  for (int i = 0; i < 4; ++i) qa[i] = a[i], qb[i] = b[i];
  normaliseQuaternion(qa);
  normaliseQuaternion(qb);
  double dot = qa[0] * qb[0] + qa[1] * qb[1] + qa[2] * qb[2] + qa[3] * qb[3];
  if (dot < 0.0) {
    dot = -dot;
    for (double& c : qb) c = -c;
  }
  double wa = 1.0 - s, wb = s;
  if (dot < 1.0 - 1e-9) {
    const double angle = std::acos(std::min(dot, 1.0)), sine = std::sin(angle);
    wa = std::sin((1.0 - s) * angle) / sine;
    wb = std::sin(s * angle) / sine;
  }
  for (int i = 0; i < 4; ++i) out[i] = wa * qa[i] + wb * qb[i];
  normaliseQuaternion(out);
}

}  // namespace

void Sampler::sample(double t, bool rotation, double* out) const {
  const std::size_t keys = times.size(), w = static_cast<std::size_t>(width);
  const bool cubic = interpolation == Interpolation::CubicSpline;
  // The value of key k (CUBICSPLINE stores in-tangent, value, out-tangent per key).
  const auto value = [&](std::size_t k) { return values.data() + (cubic ? 3 * k + 1 : k) * w; };
  const auto hold = [&](std::size_t k) {
    std::copy(value(k), value(k) + w, out);
    if (rotation) normaliseQuaternion(out);
  };
  if (keys == 1 || t <= times.front()) return hold(0);
  if (t >= times.back()) return hold(keys - 1);
  // The segment [times[k], times[k + 1]) that holds t.
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  if (interpolation == Interpolation::Step) return hold(k);
  const double span = static_cast<double>(times[k + 1]) - times[k];
  const double s = (t - times[k]) / span;
  if (!cubic) {
    if (rotation) return slerp(value(k), value(k + 1), s, out);
    for (std::size_t i = 0; i < w; ++i) out[i] = (1.0 - s) * value(k)[i] + s * value(k + 1)[i];
    return;
  }
  // glTF 2.0, Appendix C: the Hermite spline through the two values with tangents scaled by the
  // segment's length.
  const double s2 = s * s, s3 = s2 * s;
  const float* outTangent = value(k) + w;  // key k's out-tangent follows its value
  const float* inTangent = value(k + 1) - w;
  for (std::size_t i = 0; i < w; ++i)
    out[i] = (2 * s3 - 3 * s2 + 1) * value(k)[i] + span * (s3 - 2 * s2 + s) * outTangent[i] +
             (-2 * s3 + 3 * s2) * value(k + 1)[i] + span * (s3 - s2) * inTangent[i];
  if (rotation) normaliseQuaternion(out);
}

}  // namespace illum
