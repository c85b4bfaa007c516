#include "task/pose_ease.hpp"

#include <algorithm>

#include "geometry/geometry.hpp"

namespace pourlab::task {

double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

geometry::Pose ease_pose(const geometry::Pose& from, const geometry::Pose& to, double u) {
  return geometry::interpolate(from, to, smoothstep(u));  // exactly `to` at the end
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
