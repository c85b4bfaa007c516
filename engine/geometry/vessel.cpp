// The exact Shape over convex parts (see vessel.hpp).
#include "geometry/vessel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/angles.hpp"
#include "geometry/level_solver.hpp"

namespace pourlab::geometry {
namespace {

void check_finite(const Orientation& o, const char* what) {
  if (!std::isfinite(o.theta) || !std::isfinite(o.phi) || !std::isfinite(o.psi))
    throw GeometryError(std::string(what) + ": orientation is not finite (NaN or infinity)");
}
void check_finite(double x, const char* what, const char* name) {
  if (!std::isfinite(x))
    throw GeometryError(std::string(what) + ": " + name + " is not finite (NaN or infinity)");
}
void check_up(const Vec3& u, const char* what) {
  if (!u.allFinite() || std::abs(u.squaredNorm() - 1) > 1e-9)
    throw GeometryError(std::string(what) + ": up vector is not a finite unit vector");
}

}  // namespace

Vessel::Vessel(VesselParts parts)
    : describe_(std::move(parts.describe)),
      cavity_(std::move(parts.cavity)),
      outer_(std::move(parts.outer)),
      outer_overlap_(std::move(parts.outer_overlap)),
      mouth_(std::move(parts.mouth)),
      axisymmetric_(parts.axisymmetric) {
  for (const auto& p : cavity_) radius_ = std::max(radius_, p->reach());
  for (const auto& p : outer_) radius_ = std::max(radius_, p->reach());
  radius_ = std::max(radius_, mouth_.reach());
  rim_ = mouth_.loop(128);
  // Only the top part of a stack (or the one part) is open.
  for (std::size_t i = 0; i < cavity_.size(); ++i)
    cavity_[i]->append_mesh(cavity_mesh_, i + 1 == cavity_.size());
  if (outer_.empty()) outer_mesh_ = cavity_mesh_;
  for (std::size_t i = 0; i < outer_.size(); ++i)
    outer_[i]->append_mesh(outer_mesh_, i + 1 == outer_.size());
}

Cut Vessel::cut_cavity(const Vec3& u, double H) const {
  Cut sum;
  for (const auto& p : cavity_) {
    const Cut c = p->cut(u, H);
    sum.volume += c.volume;
    sum.area += c.area;
  }
  return sum;
}

double Vessel::below_outer(const Vec3& u, double H) const {
  // The union of the outer parts: inclusion-exclusion over their pairwise overlaps.
  double v = 0;
  for (const auto& p : outer_) v += p->cut(u, H).volume;
  for (const auto& p : outer_overlap_) v -= p->cut(u, H).volume;
  return std::max(0.0, v);
}

double Vessel::cavity_lowest(const Vec3& u) const {
  double m = std::numeric_limits<double>::infinity();
  for (const auto& p : cavity_) m = std::min(m, p->lowest(u));
  return m;
}

double Vessel::highest_closed(const Vec3& u) const {
  double m = -std::numeric_limits<double>::infinity();
  for (const auto& p : cavity_) m = std::max(m, p->highest(u));
  return m;
}

double Vessel::closed_volume() const {
  double v = 0;
  for (const auto& p : cavity_) v += p->volume();
  return v;
}

double Vessel::level_closed(const Vec3& u, double V) const {
  const double lo = cavity_lowest(u), hi = highest_closed(u), total = closed_volume();
  const double a_hi = cut_cavity(u, hi).area;  // from below: a level top's whole area
  if (cavity_.size() == 1) return cavity_[0]->solve_level(u, V, lo, hi, total, a_hi);
  return solve_level([&](double H) { return cut_cavity(u, H); }, V, lo, hi, total, a_hi);
}

bool Vessel::lid_centroid_closed(const Vec3& u, double H, Vec3& centroid) const {
  // With V(u, H) = vol {p : u.p < H}: dV/dH = A and dV/du = -(integral of p over the lid),
  // so at fixed V, dH/du = (integral of p) / A, the lid's centroid.
  Vec3 moment = Vec3::Zero();
  for (const auto& p : cavity_) {
    Vec3 m;
    if (!p->lid_moment(u, H, m)) return false;
    moment += m;
  }
  const double area = cut_cavity(u, H).area;
  if (!(area > 0)) return false;
  centroid = moment / area;
  return true;
}

// ---- keyed by world up in the vessel frame ------------------------------------------

double Vessel::volume_up(const Vec3& u, double H) const {
  check_up(u, "volume");
  check_finite(H, "volume", "level H");
  const double top = mouth_.lowest_height(u);
  if (H <= cavity_lowest(u)) return 0;
  return cut_cavity(u, std::min(H, top)).volume;
}

double Vessel::capacity_up(const Vec3& u) const {
  check_up(u, "capacity");
  const double top = mouth_.lowest_height(u);
  if (top <= cavity_lowest(u)) return 0;
  return cut_cavity(u, top).volume;
}

double Vessel::lowest_up(const Vec3& u) const {
  check_up(u, "lowest");
  return cavity_lowest(u);
}

double Vessel::surface_area_up(const Vec3& u, double H) const {
  check_up(u, "surface_area");
  check_finite(H, "surface_area", "level H");
  // dV/dH from below: v is clamped at the pour point, so above it the slope is 0.
  if (H > mouth_.lowest_height(u) || H <= cavity_lowest(u)) return 0;
  return cut_cavity(u, H).area;
}

double Vessel::level_up(const Vec3& u, double V) const {
  check_up(u, "level");
  check_finite(V, "level", "volume V");
  const double lo = cavity_lowest(u);
  const double hi = mouth_.lowest_height(u);
  if (V <= 0 || hi <= lo) return std::min(lo, hi);
  const Cut full = cut_cavity(u, hi);
  if (V >= full.volume) return hi;
  // One part (a convex vessel) solves itself: a polyhedron knows its vertex heights.
  if (cavity_.size() == 1) return cavity_[0]->solve_level(u, V, lo, hi, full.volume, full.area);
  return solve_level([&](double H) { return cut_cavity(u, H); }, V, lo, hi, full.volume, full.area);
}

// ---- keyed by orientation -------------------------------------------------------------

double Vessel::volume(const Orientation& o, double H) const {
  check_finite(o, "volume");
  return volume_up(up_in_vessel(o), H);
}

double Vessel::level(const Orientation& o, double V) const {
  check_finite(o, "level");
  return level_up(up_in_vessel(o), V);
}

double Vessel::surface_area(const Orientation& o, double H) const {
  check_finite(o, "surface_area");
  return surface_area_up(up_in_vessel(o), H);
}

double Vessel::capacity(const Orientation& o) const {
  check_finite(o, "capacity");
  return capacity_up(up_in_vessel(o));
}

double Vessel::lowest(const Orientation& o) const {
  check_finite(o, "lowest");
  return lowest_up(up_in_vessel(o));
}

namespace {
/// F at up vector u and rotation r of one orientation. Its height is the very value level()
/// and capacity() use, so level(o, Vm) == F.y.
Vec3 pour_point_at(const Mouth& mouth, const Vec3& u, const Mat3& r) {
  Vec3 F = r * mouth.lowest_point(u);
  F.y() = mouth.lowest_height(u);
  return F;
}
}  // namespace

Vec3 Vessel::pour_point(const Orientation& o) const {
  check_finite(o, "pour_point");
  return pour_point_at(mouth_, up_in_vessel(o), rotation(o));
}

Shape::AtOrientation Vessel::at_orientation(const Orientation& o, const Mat3& rot, unsigned parts) const {
  check_finite(o, "capacity");
  // The same operations as capacity(o), pour_point(o) and lowest_outer(o), u computed once.
  AtOrientation a;
  a.up = up_in_vessel(o);
  if (parts & kWithCapacity) a.capacity = capacity_up(a.up);
  a.pour_point = pour_point_at(mouth_, a.up, rot);
  if (parts & kWithLowestOuter) a.lowest_outer = lowest_outer_up(a.up);
  return a;
}

double Vessel::capacity_tilted(const Vec3& u) const {
  if (!axisymmetric_) return capacity_up(u);
  // Round about y: capacity_up depends on u.y = cos(tilt) alone, so the tilt about z stands
  // for every direction. Linear between nodes pi / kTiltNodes apart (0.09 degrees): within
  // 1.4e-4 cc of the cut on a hemisphere r = 5 and 7e-3 cc (1.1e-5 of its capacity) on a
  // cylinder r = 4, h = 12, whose capacity has a kink where the surface reaches the bottom's
  // edge (Properties.CapacityTiltedIsTheCutWithinItsTable: below 2e-5 of the capacity).
  std::call_once(tilt_once_, [this] {
    tilt_capacity_.resize(kTiltNodes + 1);
    for (int k = 0; k <= kTiltNodes; ++k) {
      const double a = kPi * k / kTiltNodes;
      tilt_capacity_[static_cast<std::size_t>(k)] = capacity_up(Vec3(std::sin(a), std::cos(a), 0.0));
    }
  });
  const double f = std::acos(std::clamp(u.y(), -1.0, 1.0)) * (kTiltNodes / kPi);
  const int k = std::clamp(static_cast<int>(f), 0, kTiltNodes - 1);
  const double t = f - k, c0 = tilt_capacity_[static_cast<std::size_t>(k)];
  return c0 + t * (tilt_capacity_[static_cast<std::size_t>(k) + 1] - c0);
}

double Vessel::volume_outer(const Orientation& o, double H) const {
  check_finite(o, "volume_outer");
  check_finite(H, "volume_outer", "level H");
  const Vec3 u = up_in_vessel(o);
  if (outer_.empty()) return volume_up(u, H);
  // The wall below H plus the liquid the cavity holds up to the pour point:
  // outer(H) - cavity(H) + cavity(min(H, F.y)).
  const double top = mouth_.lowest_height(u);
  const double wall = below_outer(u, H) - cut_cavity(u, H).volume;
  return std::max(0.0, wall) + (H <= cavity_lowest(u) ? 0.0 : cut_cavity(u, std::min(H, top)).volume);
}

double Vessel::capacity_outer(const Orientation& o) const {
  check_finite(o, "capacity_outer");
  const Vec3 u = up_in_vessel(o);
  if (outer_.empty()) return capacity_up(u);
  return below_outer(u, mouth_.lowest_height(u));
}

double Vessel::lowest_outer(const Orientation& o) const {
  check_finite(o, "lowest_outer");
  return lowest_outer_up(up_in_vessel(o));
}

double Vessel::lowest_outer_up(const Vec3& u) const {
  if (outer_.empty()) return cavity_lowest(u);
  double m = std::numeric_limits<double>::infinity();
  for (const auto& p : outer_) m = std::min(m, p->lowest(u));
  return m;
}

double Vessel::lip_width(const Orientation& o, double dz) const {
  check_finite(o, "lip_width");
  check_finite(dz, "lip_width", "head dz");
  return mouth_.crest_width(up_in_vessel(o), dz);
}

bool Vessel::inside_cavity(const Vec3& p) const {
  for (const auto& part : cavity_)
    if (part->contains(p)) return true;
  return false;
}

bool Vessel::inside_outer(const Vec3& p) const {
  if (outer_.empty()) return inside_cavity(p);
  for (const auto& part : outer_)
    if (part->contains(p)) return true;
  return false;
}

}  // namespace pourlab::geometry
