#pragma once
// The exact Shape: a cavity made of convex parts with disjoint interiors (one part for a
// convex vessel, several for a composite one), an optional outer body (cavity plus wall)
// made the same way, and a mouth. Every function reduces to cutting the parts with the
// horizontal plane at the vessel's orientation.
#include <memory>
#include <mutex>
#include <vector>

#include "geometry/convex_part.hpp"
#include "geometry/geometry.hpp"
#include "geometry/mouth.hpp"

namespace pourlab::geometry {

struct VesselParts {
  std::string describe;                              // canonical shape string
  std::vector<std::unique_ptr<ConvexPart>> cavity;   // at least one
  std::vector<std::unique_ptr<ConvexPart>> outer;    // empty: no wall
  // Where two outer parts overlap (walled composites: each part's wall is its own faces
  // pushed out, so neighbours' walls overlap at the joint): counted once by subtracting.
  std::vector<std::unique_ptr<ConvexPart>> outer_overlap;
  Mouth mouth;                                       // of the last cavity part
  bool axisymmetric = false;                         // all parts round about y
  double wall = 0;                                   // an analytic shape's wall thickness
  double bottom = 0, top = 0;                        // y extent of the cavity
};

class Vessel final : public Shape {
 public:
  explicit Vessel(VesselParts parts);

  std::string describe() const override { return describe_; }
  double radius() const override { return radius_; }
  double volume(const Orientation& o, double H) const override;
  double level(const Orientation& o, double V) const override;
  double surface_area(const Orientation& o, double H) const override;
  double capacity(const Orientation& o) const override;
  Vec3 pour_point(const Orientation& o) const override;
  double lowest(const Orientation& o) const override;
  double volume_outer(const Orientation& o, double H) const override;
  double capacity_outer(const Orientation& o) const override;
  double lowest_outer(const Orientation& o) const override;
  double lip_width(const Orientation& o, double dz) const override;
  AtOrientation at_orientation(const Orientation& o, const Mat3& rot, unsigned parts) const override;
  double capacity_tilted(const Vec3& u) const override;
  const std::vector<Vec3>& rim() const override { return rim_; }
  bool inside_cavity(const Vec3& p) const override;
  bool inside_outer(const Vec3& p) const override;
  const Mesh& cavity_mesh() const override { return cavity_mesh_; }
  const Mesh& outer_mesh() const override { return outer_mesh_; }

  double volume_up(const Vec3& u, double H) const override;
  double level_up(const Vec3& u, double V) const override;
  double capacity_up(const Vec3& u) const override;
  double lowest_up(const Vec3& u) const override;
  double surface_area_up(const Vec3& u, double H) const override;
  double lowest_outer_up(const Vec3& u) const;

  // For the tables (tabled.cpp): the cavity as a closed body, not clamped at the mouth.
  Cut cut_closed(const Vec3& u, double H) const { return cut_cavity(u, H); }
  double lowest_closed(const Vec3& u) const { return cavity_lowest(u); }
  double highest_closed(const Vec3& u) const;
  double closed_volume() const;
  /// h of the closed body: the level below which it holds V, 0 < V < closed_volume().
  double level_closed(const Vec3& u, double V) const;
  /// Centroid of the closed body's section at level H (false when some part cannot say, or
  /// the section is empty). It is the gradient of h at fixed volume with respect to u.
  bool lid_centroid_closed(const Vec3& u, double H, Vec3& centroid) const;
  double pour_height(const Vec3& u) const { return mouth_.lowest_height(u); }
  /// True when every part is a solid of revolution about y and the mouth a circle, so that
  /// only u.y matters.
  bool axisymmetric() const { return axisymmetric_; }

 private:
  Cut cut_cavity(const Vec3& u, double H) const;
  double below_outer(const Vec3& u, double H) const;
  double cavity_lowest(const Vec3& u) const;

  std::string describe_;
  std::vector<std::unique_ptr<ConvexPart>> cavity_;
  std::vector<std::unique_ptr<ConvexPart>> outer_;
  std::vector<std::unique_ptr<ConvexPart>> outer_overlap_;
  Mouth mouth_;
  double radius_ = 0;
  std::vector<Vec3> rim_;
  bool axisymmetric_ = false;
  Mesh cavity_mesh_, outer_mesh_;
  // capacity_tilted's table (round shapes): capacity_up at tilts pi k / kTiltNodes, made
  // once, at the first call (a shape is immutable and shared; the table is a pure function
  // of it).
  mutable std::once_flag tilt_once_;
  mutable std::vector<double> tilt_capacity_;
};

}  // namespace pourlab::geometry
