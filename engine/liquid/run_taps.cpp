// Stage "taps" (MODEL.md 3, step 6): each open tap owes rate * dt of liquid per step and
// emits it as whole particles; the sub-particle remainder is carried in the tap (not yet
// emitted, so not in the ledger) until it makes a whole one.
#include <cmath>

#include "liquid/world_data.hpp"

namespace pourlab::liquid {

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
    // Their slots are appended at once.
    const auto births = static_cast<std::size_t>(t.carry / w.qpp);
    std::size_t slot = w.particles.grow(births);
    for (std::size_t i = 0; i < births; ++i, ++slot) {
      // A uniform point of the nozzle's disc by rejection (exact, and the same draws on
      // every platform).
      double a, b;
      do {
        a = w.rng.uniform(-1.0, 1.0);
        b = w.rng.uniform(-1.0, 1.0);
      } while (a * a + b * b > 1.0);
      // Born at a random moment tau of this step: it has flown for tau already, so the
      // stream is even rather than a stack of sheets one step apart.
      const double tau = w.def.dt * w.rng.uniform();
      const Vec3 pos = t.def.position + t.def.radius * (a * u + b * v) + vel * tau + 0.5 * tau * tau * g;
      const Vec3 now = vel + g * tau;
      w.particles.set(slot, pos, previous_position(w, pos, now), t.def.kind, w.qpp);
      w.flows[t.def.kind].emitted += w.qpp;
      t.carry -= w.qpp;
    }
    w.stats.emitted += births;
  }
}

}  // namespace pourlab::liquid
