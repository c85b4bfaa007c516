#pragma once
// The level of a vessel ("pot") whose liquid has other vessels dipped into it, (8)-(11).
//
// Below level H the pot's cavity holds its liquid V and the parts of the dipped vessels'
// bodies (cavity plus wall: v+) below H. So H solves
//     f(H) = v_pot(H) - U(H) - V = 0,   U(H) = sum_j v+_j(H + C_pot.y - C_j.y)     (9), (11)
// on [lowest point, pour point]. f(lowest) = -U - V <= 0; if f(pour point) <= 0 the pot is
// full and overflows (17). Otherwise there is a root in between, and a bracketing method
// finds it whatever the shapes: Illinois (regula falsi that halves the weight of a stale
// end), falling back to bisection when a step does not shrink the bracket enough, so it
// converges in at most about 80 evaluations and usually in 20-25.
//
// The paper's iteration (21), H <- h_pot(V + U(H)), is a fixed-point map whose slope is
// a / A (the dipped body's cross-section at the surface over the pot's). It converges only
// linearly, at that rate: as the dipped vessel grows nearly as wide as the pot the rate goes
// to 1 and the "few iterations" become thousands (w / W = 0.99995: a thousand iterations
// leave the level centimetres off); with the rate above 1 (bodies overlapping, which
// nothing in this model forbids) the root repels it. paper_iteration() is kept to show this
// in a test and in docs/liquid.md.
#include <vector>

#include "geometry/geometry.hpp"

namespace pourlab::liquid {

struct DippedBody {
  const geometry::Shape* shape = nullptr;
  geometry::Orientation orientation;
  double offset = 0;  // C_pot.y - C_j.y: the pot's level H is level H + offset for body j
};

struct DipProblem {
  const geometry::Shape* pot = nullptr;
  geometry::Orientation orientation;
  double volume = 0;  // V (cc) in the pot
  std::vector<DippedBody> dipped;
};

struct DipSolution {
  double level = 0;      // H relative to the pot's C
  double displaced = 0;  // U(H)
  bool full = false;     // f(pour point) <= 0: level at the pour point, overflowing
  int evaluations = 0;   // of f
};

/// U(H) of the problem.
double displaced_volume(const DipProblem& p, double level);

/// The bracketed solver; `tolerance` is on the level (cm).
DipSolution solve_dip(const DipProblem& p, double tolerance = 1e-9);

struct PaperIterationResult {
  double level = 0;
  int iterations = 0;
  bool converged = false;
};
/// The paper's iteration (21) from the undisturbed level, stopping when successive levels
/// differ by less than `tolerance` or after `max_iterations`.
PaperIterationResult paper_iteration(const DipProblem& p, double tolerance, int max_iterations);

}  // namespace pourlab::liquid
