#pragma once
// What the catch stage needs to know about a vessel's shape, derived once when the vessel is
// added (shapes are immutable, so copies of the world share it): the plane and polygon of
// the mouth, and the outer body's triangles for the run-off test, in the vessel frame.
#include <array>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "geometry/geometry.hpp"

namespace pourlab::liquid {

using geometry::Vec3;

struct CatchTriangle {
  Vec3 a, e1, e2;  // a, b - a, c - a
  Vec3 normal;     // outward unit normal
  bool lid = false;  // in the mouth's plane: a wall only where it lies outside the mouth
};

struct CatchShape {
  double radius = 0;            // bounding sphere about C
  Vec3 mouth_centre;            // centroid of the rim
  Vec3 mouth_normal;            // unit, pointing out of the cavity through the mouth
  Vec3 mouth_u, mouth_w;        // orthonormal basis of the mouth plane
  std::vector<std::array<double, 2>> mouth_polygon;  // rim in (u, w) coordinates
  // Squared radii about the mouth's centre of a disc inside the polygon and one enclosing
  // it: a round mouth (a 128-gon) answers in_mouth without walking its edges.
  double mouth_inner2 = 0, mouth_outer2 = 0;
  // The outer body lies on the cavity's side of the mouth plane (an upright cup, a box, a
  // flask: anything whose rim is its top), up to kPlaneTol: then a path above the plane
  // touches nothing, and one that crosses the plane well inside the mouth is caught, both
  // without the wall test (catch_particles.cpp).
  static constexpr double kPlaneTol = 1e-9;
  bool below_mouth = false;
  std::vector<CatchTriangle> outer;  // outer body; its lid over the mouth is open (`lid`)
  Vec3 outer_min, outer_max;         // box of the outer body
  // The tessellation's error bound (cm): the analytic body lies within the outer mesh's
  // extent grown by this (the broad phase's box and the axis reach below rest on it).
  double pad = 0;
  // Squared reach about the vessel's y axis: the outer mesh's vertices and the rim lie
  // within sqrt(axis_reach2) - pad of it, so a segment that stays farther than that from
  // the axis meets no face, no mouth and no analytic body (beyond_reach). An upright round
  // cup's box has corners 1.4 times as far out, where most of the paths it is asked about
  // (rain beside it, its own pour falling past its wall) go by.
  double axis_reach2 = 0;
  // Runs of kGroup consecutive triangles (tessellations list neighbours together) with
  // their boxes: a segment tests the ~64 boxes of a round vessel, then a few runs' faces.
  static constexpr std::size_t kGroup = 32;
  std::vector<std::array<Vec3, 2>> group_box;

  /// Could the segment q0 -> q1 (vessel frame) touch the vessel at all? Its box against the
  /// outer body's box (which contains the mouth).
  bool near(const Vec3& q0, const Vec3& q1) const {
    const Vec3 lo = q0.cwiseMin(q1), hi = q0.cwiseMax(q1);
    return !((hi.array() < outer_min.array() - 1e-6).any() || (lo.array() > outer_max.array() + 1e-6).any());
  }
  /// Does the segment q0 -> q1 (vessel frame) stay beyond the axis reach? Its nearest point
  /// to the y axis in x-z: an end, or the foot of the perpendicular, whose squared distance
  /// (a x d)^2 / |d|^2 is compared without dividing. Rounding is some 1e-16 relative, far
  /// inside the pad, so the test is conservative.
  bool beyond_reach(const Vec3& q0, const Vec3& q1) const {
    const double ax = q0.x(), az = q0.z(), dx = q1.x() - ax, dz = q1.z() - az;
    const double along = ax * dx + az * dz;  // q0 . d: >= 0, moving away, q0 is nearest
    if (along >= 0.0) return ax * ax + az * az > axis_reach2;
    const double d2 = dx * dx + dz * dz;
    if (-along >= d2) return q1.x() * q1.x() + q1.z() * q1.z() > axis_reach2;  // q1 nearest
    const double cross = ax * dz - az * dx;
    return cross * cross > axis_reach2 * d2;
  }
  /// Does the point (vessel frame) on the mouth plane lie inside the mouth polygon?
  bool in_mouth(const Vec3& p) const;
  /// First hit of the segment q0 -> q1 with the outer body: parameter in [0, 1] and the
  /// triangle's outward normal; false if none.
  bool first_hit(const Vec3& q0, const Vec3& q1, double& t, Vec3& normal) const;
};

std::shared_ptr<const CatchShape> make_catch_shape(const geometry::Shape& shape);

}  // namespace pourlab::liquid
