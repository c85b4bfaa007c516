#pragma once
// A convex body in the vessel frame: the building block of every cavity and outer body.
// A vessel's cavity is one part (a convex vessel) or a union of parts with disjoint
// interiors (a composite vessel); its outer body likewise. Everything a Shape answers about
// level and volume reduces to cutting parts with the plane {p : u.p = H}, where u is world
// up expressed in the vessel frame (docs/model.md section 2).
#include <Eigen/Geometry>  // cross products

#include "geometry/geometry.hpp"

namespace pourlab::geometry {

/// Volume of a part below a plane and the area of the cut (the lid, dV/dH).
struct Cut {
  double volume = 0;
  double area = 0;
};

class ConvexPart {
 public:
  virtual ~ConvexPart() = default;
  /// Volume of {p in part : u.p < H} and the area of the part's section by u.p = H.
  /// u must be a unit vector. Never allocates (the liquid world calls it every step).
  virtual Cut cut(const Vec3& u, double H) const = 0;
  /// h for this part alone: the level in [lo, hi] at which the volume below is `target`,
  /// where V(lo) = 0 <= target <= V(hi) = v_hi and a_hi is the lid area at hi. The default is
  /// the generic bracketed solver (level_solver.hpp); a part that knows more overrides it.
  virtual double solve_level(const Vec3& u, double target, double lo, double hi, double v_hi,
                             double a_hi) const;
  /// First moment of the section by u.p = H (integral of p over it), for the tables: the
  /// gradient of the level at fixed volume is the lid's centroid (tabled.cpp). False when
  /// the part does not compute it.
  virtual bool lid_moment(const Vec3& u, double H, Vec3& moment) const {
    (void)u, (void)H, (void)moment;
    return false;
  }
  /// min and max of u.p over the part.
  virtual double lowest(const Vec3& u) const = 0;
  virtual double highest(const Vec3& u) const = 0;
  /// Whole volume.
  virtual double volume() const = 0;
  /// Inside or on the boundary, within a relative tolerance.
  virtual bool contains(const Vec3& p) const = 0;
  /// Largest distance from the origin (C) to a point of the part.
  virtual double reach() const = 0;
  /// Appends the surface, outward counter-clockwise; with `open`, without the part's mouth
  /// face (a round part's top cap, a polyhedron's designated open face).
  virtual void append_mesh(Mesh& mesh, bool open) const = 0;
};

}  // namespace pourlab::geometry
