// The default level solve of a convex part: the generic bracketed solver over its cuts.
#include "geometry/convex_part.hpp"

#include "geometry/level_solver.hpp"

namespace pourlab::geometry {

double ConvexPart::solve_level(const Vec3& u, double target, double lo, double hi, double v_hi,
                               double a_hi) const {
  return pourlab::geometry::solve_level([&](double H) { return cut(u, H); }, target, lo, hi, v_hi, a_hi);
}

}  // namespace pourlab::geometry
