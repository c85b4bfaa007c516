#pragma once
// h (3): the level H at which a monotone volume function V(H) reaches a target, by Newton's
// method with dV/dH = the lid area, kept inside a bisection bracket so that it always
// converges: every step that would leave the bracket (or has no slope) bisects instead,
// and the bracket shrinks at every evaluation. MODEL.md section 5 measured about 4
// evaluations to 1e-12 relative over random tilts.
#include <algorithm>
#include <cmath>

#include "geometry/convex_part.hpp"

namespace pourlab::geometry {

/// f(H) returns Cut{V(H), dV/dH}. V(lo) = 0 <= target <= V(hi) = v_hi, slope at hi a_hi.
template <class F>
double solve_level(const F& f, double target, double lo, double hi, double v_hi, double a_hi) {
  // Stop when the volume is within 1e-13 of the smaller of the volume below and the volume
  // still missing (so a tiny V = 1e-12 Vm is still solved to its own precision), or when
  // the bracket is a few ulps wide.
  const double tol_v = 1e-13 * std::min(target, v_hi - target);
  double x = hi;
  double vx = v_hi, ax = a_hi;
  double next = ax > 0 ? x - (vx - target) / ax : 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) return x;  // bracket at machine resolution
    x = next;
    const Cut c = f(x);
    vx = c.volume;
    ax = c.area;
    const double err = vx - target;
    if (std::abs(err) <= tol_v) return x;
    if (err < 0) lo = x;
    else hi = x;
    if (hi - lo <= 4e-16 * (std::abs(lo) + std::abs(hi))) return x;
    next = ax > 0 ? x - err / ax : 0.5 * (lo + hi);
  }
  return x;
}

}  // namespace pourlab::geometry
