#pragma once
// h (3): the level H at which a monotone volume function V(H) reaches a target, kept inside
// a bracket [lo, hi] with V(lo) <= target <= V(hi) that shrinks at every evaluation, so it
// always converges and never leaves the bracket.
//
// Each step interpolates V over the current bracket by the cubic Hermite polynomial through
// the values AND slopes (the lid areas, dV/dH) at both ends, and steps to where that cubic
// reaches the target. Why a cubic: for a convex polyhedron at a fixed tilt the lid area is
// quadratic between consecutive vertex heights (docs/model.md section 5), so V is exactly cubic
// there -- once the bracket lies between two vertex heights the step IS the root (to
// rounding). For smooth V (round vessels) the step is at least as good as Newton's from the
// nearer end. A step that would leave the bracket, or one that did not halve the error,
// is followed by bisection. Measured (tests/bench/geometry_bench.cpp queries): about 2.1
// evaluations per h for the 64-face cup, 1.9 for a box, 1.5 for a bowl (docs/geometry.md).
#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/convex_part.hpp"

namespace pourlab::geometry {

/// One end of a bracket: level, volume below it, and the lid area there taken from inside
/// the bracket (from above at lo, from below at hi); a < 0: not known.
struct LevelEnd {
  double h = 0, v = 0, a = 0;
};

/// The s in [0, 1] where the Hermite cubic through (0, v0, d0) and (1, v1, d1) -- slopes per
/// unit s -- equals target, v0 <= target <= v1: Newton on the polynomial, bisection-guarded
/// (the cubic is continuous and changes sign on [0, 1], so a root is always there).
inline double hermite_root(double v0, double d0, double v1, double d1, double target) {
  const double c2 = 3 * (v1 - v0) - 2 * d0 - d1;
  const double c3 = 2 * (v0 - v1) + d0 + d1;
  const double g0 = v0 - target;
  auto g = [&](double s) { return g0 + s * (d0 + s * (c2 + s * c3)); };
  auto dg = [&](double s) { return d0 + s * (2 * c2 + s * 3 * c3); };
  double lo = 0, hi = 1;
  double s = v1 > v0 ? (target - v0) / (v1 - v0) : 0.5;  // secant start
  for (int it = 0; it < 60; ++it) {
    const double gs = g(s);
    if (gs == 0) return s;
    if (gs < 0) lo = s;
    else hi = s;
    const double slope = dg(s);
    double next = slope > 0 ? s - gs / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - s) <= 1e-16) return next;
    s = next;
  }
  return s;
}

/// What a solver may know about where V is exactly cubic: for a polyhedron, V is one cubic
/// between consecutive vertex heights. vertex_between(a, b) is the vertex height strictly
/// between a and b nearest to a (either order), or NaN when there is none.
struct NoPieces {
  double vertex_between(double, double) const { return std::numeric_limits<double>::quiet_NaN(); }
  bool known() const { return false; }
};

/// f(H) returns Cut{V(H), dV/dH}, the area from below. V(lo.h) = lo.v <= target <=
/// hi.v = V(hi.h). Stops when the volume is within 1e-13 of the smaller of the volume below
/// and the volume still missing (so a tiny V = 1e-12 Vm is still solved to its own
/// precision), or when the bracket is a few ulps wide; at most 200 evaluations.
///
/// Steps: the first is Newton's from hi when the slope at lo is unknown (exact where V is
/// linear between the root and the top: a box or cylinder whose surface cuts only the side
/// walls), otherwise the Hermite cubic's root. With pieces known (a polyhedron):
/// * a bracket with no vertex height inside is one cubic, so its Hermite root IS the
///   answer; when the cubic's own rounding is within the tolerance it is returned without
///   evaluating V there to confirm;
/// * a step that stays in the piece of the end evaluated last is moved to that piece's far
///   end instead: the root is most likely in that piece, and the bracket then becomes the
///   piece itself, whose cubic gives the root at the next step.
/// A step that did not at least halve the volume error is followed by one bisection, so the
/// bracket halves at least every other evaluation whatever V looks like.
template <class F, class Pieces = NoPieces>
double solve_level(const F& f, double target, LevelEnd lo, LevelEnd hi, const Pieces& pieces = {}) {
  const double tol_v = 1e-13 * std::min(target - lo.v, hi.v - target);
  double x = hi.h;
  double last_err = std::abs(hi.v - target);
  bool bisect = false, last_was_lo = false;
  for (int it = 0; it < 200; ++it) {
    const double width = hi.h - lo.h;
    double next = 0.5 * (lo.h + hi.h);
    if (!bisect && lo.a < 0) {
      if (hi.a > 0) next = hi.h - (hi.v - target) / hi.a;  // Newton from hi
    } else if (!bisect) {
      const double d0 = lo.a * width, d1 = hi.a * width;
      next = lo.h + hermite_root(lo.v, d0, hi.v, d1, target) * width;
      if (pieces.known() && next > lo.h && next < hi.h) {
        // Rounding of the cubic's coefficients and of its root, in volume.
        const double rounding = 8e-16 * (std::abs(lo.v) + std::abs(hi.v) + std::abs(d0) + std::abs(d1));
        if (std::isnan(pieces.vertex_between(lo.h, hi.h)) && rounding <= tol_v) return next;
        // The end evaluated last (hi at the start) and the other.
        const double near = it == 0 || !last_was_lo ? hi.h : lo.h, far = near == hi.h ? lo.h : hi.h;
        if (std::isnan(pieces.vertex_between(near, next))) {
          // The step stays in the piece of the end evaluated last, which most likely holds
          // the root: evaluate that piece's far end instead, so that the bracket becomes
          // the piece (whose cubic gives the root at the next step without evaluating) --
          // or, if the root is not in it, moves past the whole piece.
          const double end = pieces.vertex_between(next, far);
          if (!std::isnan(end) && (it == 0 || std::abs(end - next) < std::abs(next - near))) next = end;
        }
      }
    }
    if (!(next > lo.h && next < hi.h)) next = 0.5 * (lo.h + hi.h);
    if (!(next > lo.h && next < hi.h)) return x;  // bracket at machine resolution
    x = next;
    const Cut c = f(x);
    const double err = c.volume - target;
    if (std::abs(err) <= tol_v) return x;
    last_was_lo = err < 0;
    if (err < 0) lo = {x, c.volume, c.area};
    else hi = {x, c.volume, c.area};
    if (hi.h - lo.h <= 4e-16 * (std::abs(lo.h) + std::abs(hi.h))) return x;
    bisect = !bisect && std::abs(err) > 0.5 * last_err;
    last_err = std::abs(err);
  }
  return x;
}

/// The same from V(lo) = 0 with an unknown slope there, V(hi) = v_hi, slope a_hi.
template <class F>
double solve_level(const F& f, double target, double lo, double hi, double v_hi, double a_hi) {
  return solve_level(f, target, LevelEnd{lo, 0, -1}, LevelEnd{hi, v_hi, a_hi});
}

}  // namespace pourlab::geometry
