// Solving (11) for the level of a pot with vessels dipped into it (see dip_solver.hpp).
#include "liquid/dip_solver.hpp"

#include <algorithm>
#include <cmath>

namespace pourlab::liquid {

double displaced_volume(const DipProblem& p, double level) {
  double u = 0;
  for (const auto& b : p.dipped) u += b.shape->volume_outer(b.orientation, level + b.offset);
  return u;
}

DipSolution solve_dip(const DipProblem& p, double tolerance) {
  DipSolution s;
  const auto f = [&](double h) {
    ++s.evaluations;
    return p.pot->volume(p.orientation, h) - displaced_volume(p, h) - p.volume;
  };
  double lo = p.pot->lowest(p.orientation);
  double hi = p.pot->pour_point(p.orientation).y();
  if (!(hi > lo)) {  // mouth sideways or down: holds nothing
    s.level = hi;
    s.displaced = displaced_volume(p, hi);
    s.full = true;
    return s;
  }
  // f is increasing wherever the dipped bodies fit inside the pot (A_pot >= sum A_j). When a
  // user pushes one through the pot's wall they overlap and f can turn down again; the
  // physical level is then the lowest root (liquid fills from the bottom), so bracket the
  // first sign change on a coarse scan rather than trusting the ends alone.
  double flo = f(lo);
  if (flo >= 0.0) {  // nothing in it and nothing displaced
    s.level = lo;
    s.displaced = displaced_volume(p, lo);
    return s;
  }
  constexpr int kScan = 16;
  double fhi = 0.0;
  bool bracketed = false;
  const double bottom = lo, span = hi - lo;
  for (int i = 1; i <= kScan; ++i) {
    const double h = i == kScan ? hi : bottom + span * static_cast<double>(i) / kScan;
    const double fh = f(h);
    if (fh >= 0.0) {
      hi = h;
      fhi = fh;
      bracketed = true;
      break;
    }
    lo = h;
    flo = fh;
  }
  if (!bracketed) {  // below zero up to the pour point: full, and overflowing
    s.level = hi;
    s.displaced = displaced_volume(p, hi);
    s.full = true;
    return s;
  }
  // Volumes are relative to the pot's size: stop when f is within rounding of zero too.
  const double vtol = 1e-13 * std::max(1.0, p.pot->capacity(p.orientation));
  int side = 0;  // which end was kept last time (Illinois weighting)
  for (int it = 0; it < 200 && hi - lo > tolerance; ++it) {
    double x = hi - fhi * (hi - lo) / (fhi - flo);
    // Keep the secant point well inside; otherwise bisect so the bracket always shrinks.
    const double margin = 0.01 * (hi - lo);
    if (!(x > lo + margin && x < hi - margin)) x = 0.5 * (lo + hi);
    const double fx = f(x);
    if (std::abs(fx) <= vtol) {
      lo = hi = x;
      break;
    }
    if (fx < 0.0) {
      lo = x;
      flo = fx;
      if (side == -1) fhi *= 0.5;
      side = -1;
    } else {
      hi = x;
      fhi = fx;
      if (side == 1) flo *= 0.5;
      side = 1;
    }
  }
  s.level = 0.5 * (lo + hi);
  s.displaced = displaced_volume(p, s.level);
  return s;
}

PaperIterationResult paper_iteration(const DipProblem& p, double tolerance, int max_iterations) {
  PaperIterationResult r;
  double h = p.pot->level(p.orientation, p.volume);  // the undisturbed level
  for (r.iterations = 1; r.iterations <= max_iterations; ++r.iterations) {
    const double next = p.pot->level(p.orientation, p.volume + displaced_volume(p, h));
    const bool done = std::abs(next - h) < tolerance;
    h = next;
    if (done) {
      r.converged = true;
      break;
    }
  }
  r.iterations = std::min(r.iterations, max_iterations);
  r.level = h;
  return r;
}

}  // namespace pourlab::liquid
