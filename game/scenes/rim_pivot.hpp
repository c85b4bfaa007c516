#pragma once
// A held vessel tipped about the centre of its rim, as a hand pours (the `pour` and `bench`
// scenes). Private to game/scenes.
#include "geometry/geometry.hpp"

namespace pourlab::scenes {

/// The centre of a vessel's rim: the mean of its mouth polygon, in the vessel frame (zero
/// for a shape without a rim).
inline geometry::Vec3 rim_centre(const geometry::Shape& shape) {
  geometry::Vec3 c = geometry::Vec3::Zero();
  for (const auto& p : shape.rim()) c += p;
  if (!shape.rim().empty()) c /= static_cast<double>(shape.rim().size());
  return c;
}

/// The pose turned by `theta` (radians) about world z (the mouth tips towards -x) with the
/// rim centre `rim` (vessel frame) kept at `pivot` (world).
inline geometry::Pose tipped_about_rim(double theta, const geometry::Vec3& pivot, const geometry::Vec3& rim) {
  geometry::Pose p;
  p.orientation.theta = theta;
  p.position = pivot - geometry::rotation(p.orientation) * rim;
  return p;
}

}  // namespace pourlab::scenes
