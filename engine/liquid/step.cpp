// One fixed step of the world as a list of named stages (docs/architecture.md, "One step"):
// move particles -> catch -> dip and inflow -> overflow -> taps; and advance(), which turns
// frame time into fixed steps with a cap on catch-up after a hitch.
#include <cmath>
#include <stdexcept>
#include <string>

#include "liquid/liquid.hpp"
#include "liquid/vessel_cache.hpp"
#include "liquid/world_data.hpp"

namespace pourlab::liquid {

namespace {

/// Moves every vessel to its pose for this step: a fraction `f` of the way from where its
/// pending target was set to the target (f = 1 reaches it). Only the vessels in `moving` can
/// change: any other stands where it stood a step ago with its cache derived for that, so a
/// visit would leave it as it is. A vessel leaves `moving` once a step moved it nowhere.
void place_vessels(WorldData& w, double f) {
  if (!w.def.sleep_still_vessels) {
    w.moving.add_all();
    w.touched.add_all();
  }
  w.placed.clear();
  w.moved.clear();
  for (std::uint32_t i : w.moving.sorted()) {
    VesselSlot& v = w.vessels[i];
    v.prev_pose = v.pose;
    if (v.has_target) {
      v.pose = geometry::interpolate(v.frame_start, v.target, f);
      if (f >= 1.0) v.has_target = false;
    }
    refresh_cache(w, v);
    w.placed.add(i);
    if (!same_pose_bits(v.pose, v.prev_pose)) {
      w.moved.add(i);
      w.touched.add(i);
    }
    if (w.def.slosh) {
      slosh_vessel(w, i);
    } else {
      v.cache.liquid = v.pose.orientation;
      v.cache.liquid_capacity = v.cache.capacity;
      v.cache.liquid_pour_point = v.cache.pour_point;
    }
  }
  w.moving.keep_if([&](std::uint32_t i) { return w.vessels[i].has_target || w.moved.contains(i); });
  // A surface still swinging in a vessel that stands still (docs/slosh.md): it settles.
  if (w.def.slosh) {
    for (std::uint32_t i : w.sloshing.sorted())
      if (!w.placed.contains(i)) slosh_vessel(w, i);
    for (std::uint32_t i : w.placed.sorted())
      if (w.vessels[i].slosh.active) w.sloshing.add(i);
    w.sloshing.keep_if([&](std::uint32_t i) { return w.vessels[i].slosh.active; });
  }
}

template <class F>
void timed(StageObserver* obs, Stage s, F&& f) {
  if (obs) obs->begin(s);
  f();
  if (obs) obs->end(s);
}

void push_event(WorldData& w, EventType t, int vessel, int other, Quanta q) {
  Event e;
  e.type = t;
  if (vessel >= 0) e.vessel = VesselId{static_cast<std::uint32_t>(vessel)};
  if (other >= 0) e.other = VesselId{static_cast<std::uint32_t>(other)};
  e.volume_cc = to_cc(q);
  e.step = w.steps;
  e.time_s = static_cast<double>(w.steps) * w.def.dt;
  w.events.push_back(e);
}

void audit(const World& world) {
  const Ledger l = world.ledger();
  for (std::size_t k = 0; k < l.kinds.size(); ++k)
    if (l.kinds[k].error() != 0)
      throw std::logic_error("liquid ledger drifted by " + std::to_string(l.kinds[k].error()) +
                             " quanta of kind " + std::to_string(k) + " at step " +
                             std::to_string(world.step_count()));
}

void run_step(World& world, WorldData& w, StageObserver* obs) {
  w.stats = StepStats{};
  w.step_spilled = w.step_drained = 0;
  ++w.steps;  // events of this step carry the time at its end
  // "move" is the particle pass: Verlet, the catch test and removals in one stream over the
  // particles (particle_pass.cpp); "catch" hands what it caught to the vessels.
  timed(obs, Stage::move, [&] { move_and_catch(w); });
  timed(obs, Stage::catch_particles, [&] { settle_catches(w); });
  timed(obs, Stage::dip, [&] { dip_vessels(w); });
  timed(obs, Stage::overflow, [&] { overflow_vessels(w); });
  timed(obs, Stage::taps, [&] { run_taps(w); });
  // Only a world with a flowing body has the stage, so one without is observed as before.
  if (!w.bodies.empty()) timed(obs, Stage::flow, [&] { flow_bodies(w); });
  // Amounts are reported once per vessel and step, after the events of state changes. Only
  // a touched vessel has any.
  for (std::uint32_t i : w.touched.sorted()) {
    auto& v = w.vessels[i];
    const int id = static_cast<int>(i);
    if (v.step_caught > 0) push_event(w, EventType::caught, id, -1, v.step_caught);
    if (v.step_inflow > 0) push_event(w, EventType::inflow, id, v.dipped_into, v.step_inflow);
    if (v.step_poured > 0) push_event(w, EventType::poured, id, -1, v.step_poured);
    v.step_caught = v.step_poured = v.step_inflow = 0;
  }
  w.touched.clear();
  if (w.step_spilled > 0) push_event(w, EventType::spilled, -1, -1, w.step_spilled);
  if (w.step_drained > 0) push_event(w, EventType::drained, -1, -1, w.step_drained);
  w.stats.particles = w.particles.size();
  if (w.def.audit_every_step) audit(world);
}

}  // namespace

void record_event(WorldData& w, EventType t, int vessel, int other, Quanta q) {
  push_event(w, t, vessel, other, q);
}

void World::step(StageObserver* observer) {
  place_vessels(*d_, 1.0);
  run_step(*this, *d_, observer);
}

int World::advance(double frame_dt, StageObserver* observer) {
  if (!(std::isfinite(frame_dt) && frame_dt >= 0.0))
    throw LiquidError("advance: frame time must be a finite number >= 0, got " + std::to_string(frame_dt));
  WorldData& w = *d_;
  w.time_owed += frame_dt;
  // A relative tolerance so that 1/60 s frames at a 1/120 s step give exactly two steps.
  long due = static_cast<long>(std::floor(w.time_owed / w.def.dt + 1e-9));
  const long cap = w.def.max_catch_up_steps;
  if (due > cap) {
    // A hitch: take the capped number of steps and drop the rest rather than owe it (a
    // debt would make every later frame slow too: the spiral of death).
    due = cap;
    w.time_owed = 0.0;
  } else {
    w.time_owed = std::max(0.0, w.time_owed - static_cast<double>(due) * w.def.dt);
  }
  for (long s = 1; s <= due; ++s) {
    place_vessels(w, static_cast<double>(s) / static_cast<double>(due));
    run_step(*this, w, observer);
  }
  return static_cast<int>(due);
}

const char* stage_name(Stage s) {
  switch (s) {
    case Stage::move: return "move";
    case Stage::catch_particles: return "catch";
    case Stage::dip: return "dip";
    case Stage::overflow: return "overflow";
    case Stage::taps: return "taps";
    case Stage::flow: return "flow";
  }
  return "?";
}

const char* event_name(EventType t) {
  switch (t) {
    case EventType::caught: return "caught";
    case EventType::poured: return "poured";
    case EventType::overflowed: return "overflowed";
    case EventType::spilled: return "spilled";
    case EventType::drained: return "drained";
    case EventType::dipped: return "dipped";
    case EventType::undipped: return "undipped";
    case EventType::inflow: return "inflow";
    case EventType::submerged: return "submerged";
  }
  return "?";
}

PourModel parse_pour_model(const std::string& name) {
  if (name == "instant") return PourModel::instant;
  if (name == "weir") return PourModel::weir;
  throw LiquidError("invalid pour model '" + name + "', expected one of: instant, weir");
}

const char* pour_model_name(PourModel m) { return m == PourModel::weir ? "weir" : "instant"; }

}  // namespace pourlab::liquid
