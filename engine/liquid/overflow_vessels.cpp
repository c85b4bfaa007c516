// Stage "overflow" (docs/model.md 3.3, (17)-(18)): what a vessel holds above its capacity
// (counting what others displace in it, U) leaves as particles at its pour point F, moving
// with the rim. How much per step is the pour model's business (pour_model.hpp).
#include <algorithm>
#include <cmath>

#include "liquid/pour_model.hpp"
#include "liquid/vessel_cache.hpp"
#include "liquid/world_data.hpp"

namespace pourlab::liquid {

namespace {

constexpr double kVolumeEps = 1e-9;  // cc: one quantum

/// Where poured particles start: just past the lip, outside the vessel's body, found by
/// stepping out from F along the mouth's outward radius until outside the wall.
Vec3 spawn_point(const VesselSlot& v, Vec3& out_dir) {
  const geometry::Shape& s = *v.def.shape;
  const geometry::Mat3& r = v.cache.rot;
  const Vec3 f_local = r.transpose() * v.cache.liquid_pour_point;
  Vec3 d = f_local - v.catch_shape->mouth_centre;
  d -= d.dot(v.catch_shape->mouth_normal) * v.catch_shape->mouth_normal;
  if (d.squaredNorm() < 1e-18) d = v.catch_shape->mouth_u;
  d.normalize();
  Vec3 q = f_local + 0.02 * d;
  for (int i = 0; i < 100 && (s.inside_outer(q) || s.inside_cavity(q)); ++i) q += 0.02 * d;
  out_dir = r * d;
  return v.pose.position + r * q;
}

}  // namespace

void overflow_vessels(WorldData& w) {
  const double g = w.def.gravity.norm();
  // A vessel neither touched this step nor over its capacity after the last one holds,
  // displaces and can hold what it did when this stage last left it under capacity: the
  // stage would do nothing to it.
  VesselSet& visit = w.overflowing;
  visit.add_from(w.touched);
  for (std::uint32_t i : visit.sorted()) {
    auto& v = w.vessels[i];
    const double held = to_cc(v.total);
    // The sloshing plane's capacity (docs/slosh.md): the vessel's own while the surface is still.
    const double excess = held + v.displaced - v.cache.liquid_capacity;
    if (!(excess > kVolumeEps) || v.total == 0) {
      v.over_capacity = false;
      std::fill(v.pour_owed.begin(), v.pour_owed.end(), 0);
      continue;
    }
    if (!v.over_capacity) record_event(w, EventType::overflowed, static_cast<int>(i), -1, to_quanta(excess));
    v.over_capacity = true;
    PourInput in;
    in.shape = v.def.shape.get();
    in.orientation = v.cache.liquid;
    in.previous_orientation = v.cache.liquid_step == w.steps ? v.cache.prev_liquid : v.prev_pose.orientation;
    in.excess_cc = excess;
    in.gravity = g;
    in.dt = w.def.dt;
    in.discharge_coefficient = v.def.discharge_coefficient;
    in.kinematic_viscosity = mixture_viscosity(w, v);
    const PourOutput out = pour_outflow(v.def.pour, in);
    // This step's amount, split among the kinds in proportion, adds to what each kind is
    // owed: a rate model's flow under one particle per step is carried (issue 8) rather than
    // lost or hung over the lip, and each particle goes to the kind owed most, so a mixture
    // pours in its proportions to within one particle per kind.
    const Quanta excess_q = std::min(v.total, to_quanta(excess));
    const Quanta amount = std::clamp<Quanta>(to_quanta(std::min(out.volume_cc, held)), 0, excess_q);
    if (v.pour_owed.size() != v.contents.size()) v.pour_owed.assign(v.contents.size(), 0);
    const std::vector<Quanta> share = proportional_split(v, amount);
    for (std::size_t k = 0; k < share.size(); ++k)
      v.pour_owed[k] = std::min(v.pour_owed[k] + share[k], v.contents[k]);
    // Sub-particle remainders stay in the vessel (owed to a later step), unless the vessel
    // can no longer hold even one particle's worth: then they leave as a smaller particle,
    // so an upturned cup ends empty. Never pour below capacity (the budget).
    const bool flush = v.cache.liquid_capacity - v.displaced < to_cc(w.qpp);
    Vec3 out_dir;
    const Vec3 start = spawn_point(v, out_dir);
    const Vec3 local_f = v.cache.rot.transpose() * v.cache.liquid_pour_point;
    const Vec3 vel = point_velocity(w, v, local_f) + out_dir * out.lip_speed;
    const Vec3 tangent = out_dir.cross(Vec3::UnitY()).squaredNorm() > 1e-12
                             ? Vec3(out_dir.cross(Vec3::UnitY()).normalized())
                             : Vec3(Vec3::UnitX());
    const double lip = std::max(0.1, v.def.shape->lip_width(v.cache.liquid, std::max(out.head_cm, 0.05)));
    Quanta poured = 0;
    for (;;) {
      std::size_t k = 0;
      for (std::size_t j = 1; j < v.pour_owed.size(); ++j)
        if (v.pour_owed[j] > v.pour_owed[k]) k = j;
      const Quanta owed = v.pour_owed[k];
      const Quanta q = std::min(owed, w.qpp);
      if (q <= 0 || (!flush && (owed < w.qpp || poured + q > excess_q))) break;
      // Spread along the lip and over the step so a pour is a sheet, not a column.
      const Vec3 pos = start + tangent * (lip * (w.rng.uniform() - 0.5)) + vel * (w.def.dt * w.rng.uniform());
      if (w.particles.size() >= kMaxLiveParticles)
        throw LimitError("vessel '" + v.def.name + "' would pour more than " + std::to_string(kMaxLiveParticles) +
                             " particles in flight (the limit; lower particles_per_cc)",
                         LimitError::Source::vessel, static_cast<std::size_t>(&v - w.vessels.data()));
      w.particles.push(pos, previous_position(w, pos, vel), static_cast<KindId>(k), q);
      v.contents[k] -= q;
      v.total -= q;
      v.pour_owed[k] -= q;
      v.flow.poured_out[k] += q;
      poured += q;
      ++w.stats.emitted;
    }
    v.step_poured += poured;
    if (poured > 0) w.touched.add(i);
  }
  visit.keep_if([&](std::uint32_t i) { return w.vessels[i].over_capacity; });
}

}  // namespace pourlab::liquid
