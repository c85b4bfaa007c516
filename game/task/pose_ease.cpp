#include "task/pose_ease.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace pourlab::task {

double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

namespace {

// a + s (b - a) along the shorter way round; the result stays on a's side of the
// wrap (within pi of a), as a continuous angle should.
double ease_angle(double a, double b, double s) {
  const double d = std::remainder(b - a, 2 * kPi);
  return a + s * d;
}

}  // namespace

geometry::Pose ease_pose(const geometry::Pose& from, const geometry::Pose& to, double u) {
  const double s = smoothstep(u);
  if (s >= 1) return to;  // exactly the target at the end, not a rounding of it
  geometry::Pose p;
  p.position = from.position + s * (to.position - from.position);
  p.orientation.theta = ease_angle(from.orientation.theta, to.orientation.theta, s);
  p.orientation.phi = ease_angle(from.orientation.phi, to.orientation.phi, s);
  p.orientation.psi = ease_angle(from.orientation.psi, to.orientation.psi, s);
  return p;
}

geometry::Pose PoseEase::apply(const geometry::Pose& to, double t) {
  if (!active_) return to;
  const double u = seconds_ > 0 ? (t - t0_) / seconds_ : 1.0;
  if (u >= 1) {
    active_ = false;
    return to;
  }
  return ease_pose(from_, to, u);
}

}  // namespace pourlab::task
