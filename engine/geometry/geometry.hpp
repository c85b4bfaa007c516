#pragma once
// The public face of engine/geometry: vessel shapes and the four functions of docs/model.md
// section 2 -- F = f(theta, phi, psi) (2), H = h(theta, phi, V) (3), V = v(theta, phi, H) (4)
// and V+ = v+(theta, phi, H) (5) -- for any orientation.
//
// Conventions (docs/conventions.md; users and tests rely on them):
// * Vessel frame: y up, origin at C, the centre of the vessel's bounding sphere (box centre,
//   cylinder centre, hemisphere rim centre). Units cm and cc.
// * Orientation R = Rz(theta) Rx(phi) Ry(psi) acting on vessel coordinates; radians here,
//   degrees only at the command line.
// * Level H: height of the liquid surface above C, along world y. depth: height of the
//   surface above the lowest point of the cavity at that orientation.
// * v of a level below the cavity is 0; of a level at or above the pour point is Vm.
//   h of a volume <= 0 is the lowest point; of a volume >= Vm is F.y.
// * No input produces NaN, infinity or a hang: out-of-range input is clamped, non-finite
//   input throws GeometryError.
#include <Eigen/Core>
#include <Eigen/Geometry>  // Vec3::cross for every user

// Results must not depend on the x86-64 level (docs/liquid.md, "Determinism"); Eigen's
// explicit vectorization would make them (top CMakeLists.txt defines EIGEN_DONT_VECTORIZE).
#ifdef EIGEN_VECTORIZE
#error "Eigen's explicit vectorization must be off: build with EIGEN_DONT_VECTORIZE"
#endif

#include <array>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/errors.hpp"

namespace pourlab::geometry {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct Orientation {
  double theta = 0;  // about world z, applied last
  double phi = 0;    // about x, applied after psi
  double psi = 0;    // spin about the vessel's own y axis; does not change what it holds
  /// Exactly the same angles (what a cached value derived from them may be reused for).
  bool operator==(const Orientation&) const = default;
};

/// Where a vessel is: C in world coordinates (cm) and its orientation.
struct Pose {
  Vec3 position = Vec3::Zero();
  Orientation orientation;
};

/// R = Rz(theta) Rx(phi) Ry(psi): maps vessel coordinates to world axes.
Mat3 rotation(const Orientation& o);

/// The pose a fraction `f` of the way from `a` to `b`: the position along the segment, each
/// angle along its shorter way round (179 deg to -179 deg turns 2 degrees); exactly `b` for
/// f >= 1. A vessel moved by move_to (liquid) and the reconnect ease (task) both go this way.
Pose interpolate(const Pose& a, const Pose& b, double f);

/// Angle between the vessel's up axis and world up, in [0, pi].
double tilt_angle(const Orientation& o);

/// World up expressed in vessel coordinates, u = R^T (0, 1, 0): all that v, h, Vm, the
/// surface area and the lowest point depend on (psi only turns u about the vessel's axis).
/// u = (cos psi sin theta + sin psi cos theta sin phi, cos theta cos phi,
///      sin psi sin theta - cos psi cos theta sin phi).
Vec3 up_in_vessel(const Orientation& o);
/// An orientation (psi = 0) whose up_in_vessel is the unit vector u.
Orientation orientation_for_up(const Vec3& u);

/// A shape string or mesh that is not what it claims, or a non-finite argument. The message
/// names the problem and, for a mesh, the file (and line where there is one).
/// An InputError, so the command line reports it as bad input (exit 2) wherever it surfaces.
class GeometryError : public InputError {
 public:
  using InputError::InputError;
};

/// An indexed triangle mesh in the vessel frame (cm), outward-facing counter-clockwise.
struct Mesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// A vessel's shape: its cavity (what it holds), its mouth (the open rim) and, with wall
/// thickness, its outer body. Immutable after construction; safe to share between threads.
class Shape {
 public:
  virtual ~Shape() = default;

  /// Canonical shape string, e.g. "cylinder:r=4,h=12" (parse_shape(describe()) is equal).
  virtual std::string describe() const = 0;
  /// Radius r of the bounding sphere about C (encloses the outer body too).
  virtual double radius() const = 0;

  /// v (4): liquid volume below world level H (cc), clamped to [0, Vm].
  virtual double volume(const Orientation& o, double H) const = 0;
  /// h (3): the level H of volume V; monotone in V; V is clamped to [0, Vm].
  virtual double level(const Orientation& o, double V) const = 0;
  /// dV/dH: area of the liquid surface at level H (0 outside the cavity).
  virtual double surface_area(const Orientation& o, double H) const = 0;
  /// Vm: most the vessel holds at this orientation (0 with the mouth sideways or down).
  virtual double capacity(const Orientation& o) const = 0;
  /// F (2): where liquid leaves, the lowest point of the rim, relative to C in world axes.
  virtual Vec3 pour_point(const Orientation& o) const = 0;
  /// World y (relative to C) of the cavity's lowest point; depth = H - lowest.
  virtual double lowest(const Orientation& o) const = 0;

  /// v+ (5): volume below level H of the cavity plus the vessel's own body (what it
  /// displaces when dipped up to level H). Equals v where the vessel has no wall.
  virtual double volume_outer(const Orientation& o, double H) const = 0;
  /// Vm+: v+ at the level of the pour point.
  virtual double capacity_outer(const Orientation& o) const = 0;
  /// World y (relative to C) of the outer body's lowest point.
  virtual double lowest_outer(const Orientation& o) const = 0;

  /// Width of the mouth opening cut by a horizontal line dz above the pour point (world
  /// axes), i.e. the length of the weir crest at head dz: a circle's chord, a box's edge.
  /// 0 for dz <= 0. Used by the weir pour model (flow over the lip).
  virtual double lip_width(const Orientation& o, double dz) const = 0;

  /// pour_point(o), and capacity(o) and lowest_outer(o) when asked for (`parts`; else 0),
  /// bit for bit, in one call, with u = up_in_vessel(o); `rot` must be rotation(o). The
  /// liquid world asks for them together at every new orientation of a vessel and of its
  /// sloshing surface, and each call computed u again (and pour_point the rotation). The
  /// default asks the functions.
  static constexpr unsigned kWithCapacity = 1, kWithLowestOuter = 2;
  struct AtOrientation {
    Vec3 up = Vec3::UnitY();
    double capacity = 0;
    Vec3 pour_point = Vec3::Zero();
    double lowest_outer = 0;
  };
  virtual AtOrientation at_orientation(const Orientation& o, const Mat3& rot, unsigned parts) const {
    (void)rot;
    return {up_in_vessel(o), (parts & kWithCapacity) ? capacity(o) : 0.0, pour_point(o),
            (parts & kWithLowestOuter) ? lowest_outer(o) : 0.0};
  }
  /// capacity_up(u) for the sloshing plane (docs/slosh.md, "Cost"), whose orientation is
  /// new every step its surface moves: a shape round about its axis, whose capacity depends
  /// on the tilt acos(u.y) alone, interpolates a table over the tilt (kTiltNodes intervals,
  /// made at the first call) instead of cutting its cavity; any other shape cuts it.
  static constexpr int kTiltNodes = 2048;
  virtual double capacity_tilted(const Vec3& u) const { return capacity_up(u); }

  /// The same functions keyed by u = up_in_vessel(o) instead of the orientation: a caller
  /// that asks several questions per step computes u (six sines and cosines) once. The
  /// defaults forward to the orientation forms; the engine's shapes implement them directly.
  virtual double volume_up(const Vec3& u, double H) const {
    return volume(orientation_for_up(u), H);
  }
  virtual double level_up(const Vec3& u, double V) const { return level(orientation_for_up(u), V); }
  virtual double capacity_up(const Vec3& u) const { return capacity(orientation_for_up(u)); }
  virtual double lowest_up(const Vec3& u) const { return lowest(orientation_for_up(u)); }
  virtual double surface_area_up(const Vec3& u, double H) const {
    return surface_area(orientation_for_up(u), H);
  }

  /// The rim: a closed planar polygon in the vessel frame (the mouth), counter-clockwise
  /// seen from above (+y). For round shapes, a fine tessellation of the circle.
  virtual const std::vector<Vec3>& rim() const = 0;
  /// Inside the cavity (vessel frame, strictly inside or on the wall).
  virtual bool inside_cavity(const Vec3& p) const = 0;
  /// Inside the outer body (cavity plus wall) -- what a falling particle cannot enter
  /// except through the mouth.
  virtual bool inside_outer(const Vec3& p) const = 0;

  /// Meshes for drawing: the cavity's walls (without the mouth) and the outer body.
  virtual const Mesh& cavity_mesh() const = 0;
  virtual const Mesh& outer_mesh() const = 0;
};

/// Parses a shape string (docs/conventions.md): `hemisphere:r=5`, `box:w=30,h=30,d=30`,
/// `cylinder:r=4,h=12`, `frustum:r0=3,r1=4,h=10`, each with an optional `,wall=0.2`; or a
/// path to an OBJ file (a convex cavity, or several objects = a composite vessel).
/// Throws GeometryError naming what is wrong.
std::shared_ptr<const Shape> parse_shape(std::string_view spec);

/// Maps the mesh path a shape string names to the file to read, or throws to refuse it: a
/// caller that must confine what files a string may name (a task's sandbox) passes one.
using MeshResolver = std::function<std::string(const std::string& mesh_path)>;
/// parse_shape with every mesh path going through `resolve` first.
std::shared_ptr<const Shape> parse_shape(std::string_view spec, const MeshResolver& resolve);

/// A shape whose v, h and surface_area are served from tables built now over tilt and level
/// (the paper's plan) and interpolated, to within `tolerance` x capacity of the exact values;
/// everything else forwards to `exact`. Returns `exact` itself when tables would not pay.
std::shared_ptr<const Shape> tabled(std::shared_ptr<const Shape> exact, double tolerance);

/// Tables at a given resolution (orientation grid per axis, level nodes per table), for
/// benchmarks and tests; `bytes` receives their memory. tabled() picks these itself.
std::shared_ptr<const Shape> tabled_at(std::shared_ptr<const Shape> exact, int grid, int levels,
                                       std::size_t* bytes = nullptr);

/// Largest and mean error of a table against the exact shape over `samples` random
/// orientations and volumes: |v(h_table(V)) - V|, |v_table(H) - v(H)| and the capacity's,
/// as fractions of the upright capacity.
struct TableError {
  double max = 0;
  double mean = 0;
};
TableError table_error(const Shape& table, const Shape& exact, int samples, unsigned seed);

}  // namespace pourlab::geometry
