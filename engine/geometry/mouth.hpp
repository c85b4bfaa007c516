#pragma once
// The mouth of a vessel: the open rim, a circle (round shapes) or a convex planar polygon
// (boxes, meshes). Gives the pour point F (2) -- the rim's lowest point in the world -- and
// the weir crest width over the lip.
#include <vector>

#include <Eigen/Geometry>

#include "geometry/geometry.hpp"

namespace pourlab::geometry {

class Mouth {
 public:
  /// A circle of radius r in the plane y = y about the axis.
  static Mouth circle(double y, double r);
  /// A convex planar polygon, counter-clockwise about its outward normal.
  static Mouth polygon(std::vector<Vec3> loop);

  /// The lowest rim point for world up u (vessel frame). With the rim level (upright
  /// mouth) every point is lowest: the one furthest along +z (then +x) is taken, which is
  /// the limit of a small tilt by phi > 0.
  Vec3 lowest_point(const Vec3& u) const;
  /// u . lowest_point(u), without building the point.
  double lowest_height(const Vec3& u) const;
  /// Width of the mouth opening cut by the horizontal plane dz above the lowest rim point,
  /// never decreasing with dz: past the widest chord it stays at the widest.
  double crest_width(const Vec3& u, double dz) const;
  /// The rim as a closed loop for drawing (a circle with `segments` points).
  std::vector<Vec3> loop(int segments) const;
  double reach() const;

 private:
  bool round_ = true;
  double y_ = 0, r_ = 0;        // circle
  std::vector<Vec3> polygon_;   // polygon
  double tolerance_ = 0;        // heights this close count as level
  // The lowest vertex of a polygon in O(1): the rim's heights u.p = u.c + a x + b y in its
  // own plane (a, b = u along e1, e2) are unimodal around the convex loop, so a walk from
  // the vertex lowest for the nearest of a few directions (a table by pseudo-angle) ends
  // at the lowest in a step or two.
  Vec3 e1_ = Vec3::UnitX(), e2_ = Vec3::UnitZ();
  std::vector<int> start_;      // per pseudo-angle bucket of (-a, -b): a vertex to walk from
  double chord_at(const Vec3& u, double level) const;  // polygon chord at world height
  double lowest_by_scan(const Vec3& u) const;
};

}  // namespace pourlab::geometry
