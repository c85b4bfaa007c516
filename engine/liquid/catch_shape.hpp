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
};

struct CatchShape {
  double radius = 0;            // bounding sphere about C
  Vec3 mouth_centre;            // centroid of the rim
  Vec3 mouth_normal;            // unit, pointing out of the cavity through the mouth
  Vec3 mouth_u, mouth_w;        // orthonormal basis of the mouth plane
  std::vector<std::array<double, 2>> mouth_polygon;  // rim in (u, w) coordinates
  std::vector<CatchTriangle> outer;  // outer body without the mouth's lid
  Vec3 outer_min, outer_max;         // box of the outer body

  /// Does the point (vessel frame) on the mouth plane lie inside the mouth polygon?
  bool in_mouth(const Vec3& p) const;
  /// First hit of the segment q0 -> q1 with the outer body: parameter in [0, 1] and the
  /// triangle's outward normal; false if none.
  bool first_hit(const Vec3& q0, const Vec3& q1, double& t, Vec3& normal) const;
};

std::shared_ptr<const CatchShape> make_catch_shape(const geometry::Shape& shape);

}  // namespace pourlab::liquid
