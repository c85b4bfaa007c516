// Stage "taps" (docs/model.md 3, step 6): each open tap owes rate * dt of liquid per step and
// emits it as whole particles; the sub-particle remainder is carried in the tap (not yet
// emitted, so not in the ledger) until it makes a whole one.
#include <cmath>
#include <vector>

#include "liquid/world_data.hpp"

namespace pourlab::liquid {

namespace {

/// Draws `births` points (a, b) of the unit disc and moments tau in [0, dt). The points
/// come from a stream of their own (disc_rng), tried in bulk and each kept when inside the
/// disc (pi/4 of them) without a branch; the ones kept beyond this step's births wait in
/// disc_points for the next. So the k-th birth of a world gets the k-th point of its
/// stream and, from the world's stream, the k-th tau, however the births fall into steps:
/// runs at another dt or rate see the same nozzle points (common random numbers, which
/// keep sampling noise out of BM_CatchError's comparison of dt). Exact, and the same draws
/// on every platform. (Rejecting one try at a time, the branch on a random point
/// mispredicted one birth in four and restarted the draws' chain of multiplies: most of a
/// birth's cost.)
const std::vector<BirthDraw>& draw_births(WorldData& w, std::size_t births) {
  std::vector<DiscPoint>& points = w.disc_points;  // the spare ones first
  Rng rng = w.disc_rng;
  std::size_t kept = points.size();
  while (kept < births) {
    // A third more tries than points still wanted: usually one round.
    const std::size_t tries = (births - kept) * 4 / 3 + 4;
    points.resize(kept + tries);
    for (std::size_t k = 0; k < tries; ++k) {
      const double a = rng.uniform(-1.0, 1.0), b = rng.uniform(-1.0, 1.0);
      points[kept] = {a, b};
      kept += a * a + b * b <= 1.0;
    }
  }
  points.resize(kept);
  w.disc_rng = rng;
  std::vector<BirthDraw>& d = w.scratch_births;
  d.resize(births);
  for (std::size_t i = 0; i < births; ++i) d[i] = {points[i].a, points[i].b, w.def.dt * w.rng.uniform()};
  points.erase(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(births));
  return d;
}

}  // namespace

void run_taps(WorldData& w) {
  for (auto& t : w.taps) {
    if (!t.def.on) continue;
    t.carry += t.per_step;
    if (t.carry < w.qpp) continue;
    const Vec3 dir = t.def.direction;
    const Vec3 helper = std::abs(dir.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitZ();
    const Vec3 u = dir.cross(helper).normalized();
    const Vec3 v = dir.cross(u);
    const Vec3 vel = dir * t.def.speed;
    const Vec3 g = w.def.gravity;
    // How many whole particles the tap owes (carry >= qpp > 0 here); the rest is carried.
    const auto births = static_cast<std::size_t>(t.carry / w.qpp);
    if (w.particles.size() + births > kMaxLiveParticles)
      throw LimitError("tap '" + t.def.name + "' would make more than " + std::to_string(kMaxLiveParticles) +
                           " particles in flight (the limit; lower its rate or particles_per_cc)",
                       LimitError::Source::tap, static_cast<std::size_t>(&t - w.taps.data()));
    const Quanta owed = static_cast<Quanta>(births) * w.qpp;
    t.carry -= owed;
    w.flows[t.def.kind].emitted += owed;
    const std::vector<BirthDraw>& draw = draw_births(w, births);
    // The positions, an axis at a time over all births (no branch, nothing carried from
    // one birth to the next): born at a random moment tau of this step, a particle has
    // flown for tau already, so the stream is even rather than a stack of sheets one step
    // apart. The same operations as P(tau) in Vec3, then previous_position's.
    Particles& p = w.particles;
    const std::size_t first = p.grow(births);
    const double r = t.def.radius, dt = w.def.dt, half_dt2 = 0.5 * w.dt2;
    for (int k = 0; k < 3; ++k) {
      float* const pos = (k == 0 ? p.x : k == 1 ? p.y : p.z).data() + first;
      float* const prev = (k == 0 ? p.px : k == 1 ? p.py : p.pz).data() + first;
      const double origin = t.def.position[k], uk = u[k], vk = v[k], velk = vel[k], gk = g[k];
      for (std::size_t i = 0; i < births; ++i) {
        const double tau = draw[i].tau;
        const double at = origin + r * (draw[i].a * uk + draw[i].b * vk) + velk * tau + 0.5 * tau * tau * gk;
        pos[i] = static_cast<float>(at);
        prev[i] = static_cast<float>(previous_coordinate(at, velk + gk * tau, gk, dt, half_dt2));
      }
    }
    p.set_payload(first, births, t.def.kind, w.qpp);
    w.stats.emitted += births;
  }
}

}  // namespace pourlab::liquid
