#pragma once
// A convex solid of revolution about the vessel's y axis -- a frustum (cylinder, cone,
// beaker) or a bowl (a ball cut by a horizontal plane) -- cut EXACTLY by a tilted plane.
//
// Method. Slice the solid across its axis: at height y the slice is a disk of radius rho(y)
// and the plane u.p = H keeps the part of it where t < c(y) = (H - u_y y) / q, with t the
// coordinate along the horizontal direction (u_x, u_z) / q and q = |(u_x, u_z)| = sin(tilt).
// That part is a circular segment of area
//     seg(rho, c) = rho^2 acos(-c / rho) + c sqrt(rho^2 - c^2)      (|c| < rho),
// full (pi rho^2) for c >= rho and empty for c <= -rho. So
//     V(H) = integral over y of seg(rho(y), c(y)) dy,   dV/dH = (1/q) integral 2 sqrt(rho^2 - c^2) dy.
// The integrand has kinks where the plane meets the wall, c(y) = +-rho(y); these are found
// in closed form (linear for a frustum, quadratic for a bowl). Between kinks the slice is
// full (integrated in closed form), empty, or cut; a cut interval is integrated by
// Gauss-Legendre after the substitution y = m - (L/2) cos(pi tau), which turns the
// square-root behaviour at both ends (sqrt(y - y_kink)) into an analytic integrand, so the
// rule converges exponentially: 24 nodes give about 1e-14 relative (tests/geometry).
#include "geometry/convex_part.hpp"
#include "geometry/gauss_legendre.hpp"

namespace pourlab::geometry {

class RevolvedPart final : public ConvexPart {
 public:
  /// Frustum from y = y0 (radius r0) to y = y1 > y0 (radius r1).
  static RevolvedPart frustum(double y0, double y1, double r0, double r1);
  /// Bowl: the ball of radius R about (0, yc, 0), below the plane y = yc.
  static RevolvedPart bowl(double yc, double R);

  Cut cut(const Vec3& u, double H) const override;
  /// h: a bowl's lid area grows from 0 like the depth (a cap), so the Hermite steps know
  /// the slope at the bottom; a frustum's grows like sqrt(depth) from a rim point, or jumps
  /// to the bottom's area upright, so it starts with Newton's step from the top.
  double solve_level(const Vec3& u, double target, double lo, double hi, double v_hi,
                     double a_hi) const override;
  double lowest(const Vec3& u) const override;
  double highest(const Vec3& u) const override;
  double volume() const override;
  bool contains(const Vec3& p) const override;
  double reach() const override;
  void append_mesh(Mesh& mesh, bool open) const override;

  bool is_bowl() const { return kind_ == Kind::kBowl; }
  double bottom() const { return y0_; }
  double top() const { return y1_; }
  double radius_at(double y) const;

 private:
  enum class Kind { kFrustum, kBowl };
  RevolvedPart(Kind kind, double y0, double y1, double r0, double r1);
  /// Area of {t < c} in a disk of radius r, |c| < r, and the chord length there.
  static double segment(double r, double c, double& chord);
  /// Integral of pi rho^2 over [ya, yb] (a full slab), in closed form.
  double full_volume(double ya, double yb) const;

  static constexpr int kNodes = 24;
  Kind kind_;
  double y0_, y1_;  // axial extent, y0 < y1
  double r0_, r1_;  // frustum: radii at y0, y1; bowl: r0 = R (centre at y1)
  double slope_;    // frustum: d rho / dy
  double tolerance_;
  std::array<double, kNodes> offset_{};  // substituted nodes: y = mid + L * offset
  std::array<double, kNodes> weight_{};  // with the Jacobian, per unit length L
};

}  // namespace pourlab::geometry
