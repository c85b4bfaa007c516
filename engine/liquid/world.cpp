// World: building, checking definitions, queries, the recounted ledger and the state hash.
// The step itself is in step.cpp and the stages in their own files.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/hash.hpp"
#include "liquid/liquid.hpp"
#include "liquid/vessel_cache.hpp"
#include "liquid/world_data.hpp"

namespace pourlab::liquid {

namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }
bool finite(const Pose& p) {
  return finite(p.position) && std::isfinite(p.orientation.theta) &&
         std::isfinite(p.orientation.phi) && std::isfinite(p.orientation.psi);
}

/// A kind's physics: the slosh damping divides by the density and takes a root of nu.
void check_kind(const LiquidKind& k) {
  const auto ok = [](double x) { return std::isfinite(x) && x > 0.0 && x <= 1e9; };
  if (!ok(k.viscosity)) throw LiquidError("liquid kind '" + k.name + "': viscosity must be in (0, 1e9] mPa s");
  if (!ok(k.density)) throw LiquidError("liquid kind '" + k.name + "': density must be in (0, 1e9] g/cm^3");
}

void check_def(const WorldDef& d) {
  const auto fail = [](const std::string& what) { throw LiquidError("world definition: " + what); };
  if (!(std::isfinite(d.dt) && d.dt > 0.0 && d.dt <= 1.0)) fail("dt must be in (0, 1] s, got " + std::to_string(d.dt));
  if (d.max_catch_up_steps < 1) fail("max_catch_up_steps must be at least 1");
  if (!finite(d.gravity)) fail("gravity must be finite");
  if (!(std::isfinite(d.particles_per_cc) && d.particles_per_cc >= 1e-3 && d.particles_per_cc <= 1e6))
    fail("particles_per_cc must be in [0.001, 1e6], got " + std::to_string(d.particles_per_cc));
  if (!std::isfinite(d.kill_height) || !std::isfinite(d.floor_height)) fail("kill_height and floor_height must be finite");
  if (!(std::isfinite(d.spread) && d.spread >= 0.0)) fail("spread must be >= 0");
  if (d.kinds.empty() || d.kinds.size() > static_cast<std::size_t>(kMaxKinds))
    fail("needs 1 to 255 liquid kinds, got " + std::to_string(d.kinds.size()));
  for (const auto& k : d.kinds) check_kind(k);
}

}  // namespace

Quanta to_quanta(double cc) {
  if (!std::isfinite(cc)) throw LiquidError("volume is not a finite number");
  const double q = std::round(cc * static_cast<double>(kQuantaPerCc));
  if (std::abs(q) > 9.0e18) throw LiquidError("volume " + std::to_string(cc) + " cc is too large");
  return static_cast<Quanta>(q);
}

double LedgerAccount::relative_error() const {
  const double scale = std::max<double>(1.0, static_cast<double>(initial + emitted));
  return std::abs(static_cast<double>(error())) / scale;
}

WorldDef default_world_def() { return WorldDef{}; }
VesselDef default_vessel_def() { return VesselDef{}; }
TapDef default_tap_def() { return TapDef{}; }

World::World(WorldDef def) : d_(std::make_unique<WorldData>()) {
  check_def(def);
  d_->def = std::move(def);
  d_->qpp = std::max<Quanta>(1, static_cast<Quanta>(std::llround(1e9 / d_->def.particles_per_cc)));
  d_->particles.usual_quanta = d_->qpp;
  d_->dt2 = d_->def.dt * d_->def.dt;
  d_->rng = Rng(mix64(d_->def.seed));
  d_->disc_rng = Rng(disc_stream_seed(d_->def.seed));
  d_->script_rng = Rng(script_stream_seed(d_->def.seed));
  d_->flows.resize(d_->def.kinds.size());
}
World::World(const World& o) : d_(std::make_unique<WorldData>(*o.d_)) {}
World& World::operator=(const World& o) {
  if (this != &o) d_ = std::make_unique<WorldData>(*o.d_);
  return *this;
}
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;
World::~World() = default;

KindId World::add_kind(const LiquidKind& kind) {
  if (d_->def.kinds.size() >= static_cast<std::size_t>(kMaxKinds)) throw LiquidError("too many liquid kinds (at most 255)");
  check_kind(kind);
  for (const auto& k : d_->def.kinds)
    if (k.name == kind.name) throw LiquidError("liquid kind '" + kind.name + "' exists already");
  d_->def.kinds.push_back(kind);
  d_->flows.emplace_back();
  for (auto& v : d_->vessels) {
    v.contents.push_back(0);
    v.flow.resize(v.contents.size());
    v.pour_owed.assign(v.contents.size(), 0);
  }
  for (auto& b : d_->bodies) b.add_kind();
  return static_cast<KindId>(d_->def.kinds.size() - 1);
}

VesselId World::add_vessel(const VesselDef& def) {
  const std::string where = "vessel '" + def.name + "'";
  if (!def.shape) throw LiquidError(where + ": has no shape");
  if (!finite(def.pose)) throw LiquidError(where + ": pose is not finite");
  if (find_vessel(def.name).valid()) throw LiquidError(where + ": a vessel of that name exists already");
  if (def.contents_cc.size() > d_->def.kinds.size())
    throw LiquidError(where + ": contents for " + std::to_string(def.contents_cc.size()) +
                      " kinds, the world has " + std::to_string(d_->def.kinds.size()));
  if (d_->vessels.size() >= kMaxVessels)
    throw LimitError(where + ": a world holds at most " + std::to_string(kMaxVessels) + " vessels (the limit)",
                     LimitError::Source::none, 0);
  if (!(std::isfinite(def.discharge_coefficient) && def.discharge_coefficient > 0.0 && def.discharge_coefficient <= 1.0))
    throw LiquidError(where + ": discharge_coefficient must be in (0, 1]");
  VesselSlot v;
  v.def = def;
  v.catch_shape = make_catch_shape(*def.shape);
  v.pose = v.prev_pose = v.frame_start = v.target = def.pose;
  v.contents.assign(d_->def.kinds.size(), 0);
  v.pour_owed.assign(d_->def.kinds.size(), 0);
  for (std::size_t k = 0; k < def.contents_cc.size(); ++k) {
    if (!(def.contents_cc[k] >= 0.0)) throw LiquidError(where + ": contents must be >= 0 cc");
    const Quanta q = to_quanta(def.contents_cc[k]);
    vessel_add(v, static_cast<KindId>(k), q);
    d_->flows[k].initial += q;
  }
  v.flow = KindFlows{};
  v.flow.resize(d_->def.kinds.size());
  refresh_cache(*d_, v);
  v.cache.liquid = v.pose.orientation;
  v.cache.liquid_capacity = v.cache.capacity;
  v.cache.liquid_pour_point = v.cache.pour_point;
  d_->vessel_names.emplace(v.def.name, static_cast<std::uint32_t>(d_->vessels.size()));
  d_->vessels.push_back(std::move(v));
  // New: every stage sees it at once (and the dip stage looks at every vessel again).
  const std::size_t n = d_->vessels.size();
  for (VesselSet* s : {&d_->moving, &d_->placed, &d_->moved, &d_->touched, &d_->overflowing, &d_->caught_into, &d_->sloshing})
    s->resize(n);
  d_->moving.add(n - 1);
  d_->touched.add(n - 1);
  d_->dip.stale = true;
  return VesselId{static_cast<std::uint32_t>(n - 1)};
}

TapId World::add_tap(const TapDef& def) {
  const std::string where = "tap '" + def.name + "'";
  if (!finite(def.position) || !finite(def.direction)) throw LiquidError(where + ": position and direction must be finite");
  if (def.direction.norm() < 1e-12) throw LiquidError(where + ": direction must not be zero");
  if (!(std::isfinite(def.radius) && def.radius >= 0.0)) throw LiquidError(where + ": radius must be >= 0");
  if (!(std::isfinite(def.speed) && def.speed >= 0.0)) throw LiquidError(where + ": speed must be >= 0");
  if (def.kind >= d_->def.kinds.size()) throw LiquidError(where + ": no liquid kind " + std::to_string(def.kind));
  if (find_tap(def.name).valid()) throw LiquidError(where + ": a tap of that name exists already");
  if (d_->taps.size() >= kMaxTaps)
    throw LimitError(where + ": a world holds at most " + std::to_string(kMaxTaps) + " taps (the limit)",
                     LimitError::Source::none, 0);
  TapSlot t;
  t.def = def;
  t.def.direction = def.direction.normalized();
  d_->tap_names.emplace(t.def.name, static_cast<std::uint32_t>(d_->taps.size()));
  d_->taps.push_back(t);
  const TapId id{static_cast<std::uint32_t>(d_->taps.size() - 1)};
  set_tap_rate(id, def.rate_cc_s);
  return id;
}

VesselId World::find_vessel(const std::string& name) const {
  const auto it = d_->vessel_names.find(name);
  return it == d_->vessel_names.end() ? VesselId{} : VesselId{it->second};
}
TapId World::find_tap(const std::string& name) const {
  const auto it = d_->tap_names.find(name);
  return it == d_->tap_names.end() ? TapId{} : TapId{it->second};
}

namespace {
template <class Slots, class Id>
auto& slot(Slots& slots, Id id, const char* what) {
  if (id.index >= slots.size())
    throw LiquidError(std::string("no such ") + what + " (index " + std::to_string(id.index) + ")");
  return slots[id.index];
}
}  // namespace

void World::set_pose(VesselId id, const Pose& pose) {
  auto& v = slot(d_->vessels, id, "vessel");
  if (!finite(pose)) throw LiquidError("vessel '" + v.def.name + "': pose is not finite");
  if (!v.has_target) v.frame_start = v.pose;
  v.target = pose;
  v.has_target = true;
  d_->moving.add(id.index);  // awake: placed from the next step on
}
void World::set_tap(TapId id, bool on) { slot(d_->taps, id, "tap").def.on = on; }
void World::set_tap_rate(TapId id, double rate) {
  auto& t = slot(d_->taps, id, "tap");
  if (!(std::isfinite(rate) && rate >= 0.0 && rate <= 1e7))
    throw LiquidError("tap '" + t.def.name + "': rate must be in [0, 1e7] cc/s");
  t.def.rate_cc_s = rate;
  t.per_step = to_quanta(rate * d_->def.dt);
}
void World::set_pour_model(VesselId id, PourModel m) { slot(d_->vessels, id, "vessel").def.pour = m; }

void World::emit_particle(const Vec3& position, const Vec3& velocity, KindId kind) {
  if (!finite(position) || !finite(velocity)) throw LiquidError("emit_particle: position and velocity must be finite");
  if (kind >= d_->def.kinds.size()) throw LiquidError("emit_particle: no liquid kind " + std::to_string(kind));
  if (d_->particles.size() >= kMaxLiveParticles)
    throw LimitError("emit_particle: more than " + std::to_string(kMaxLiveParticles) + " particles in flight (the limit)",
                     LimitError::Source::none, 0);
  d_->particles.push(position, previous_position(*d_, position, velocity), kind, d_->qpp);
  d_->flows[kind].emitted += d_->qpp;
}

const WorldDef& World::def() const { return d_->def; }
double World::time() const { return static_cast<double>(d_->steps) * d_->def.dt; }
std::uint64_t World::step_count() const { return d_->steps; }
Quanta World::quanta_per_particle() const { return d_->qpp; }
std::size_t World::vessel_count() const { return d_->vessels.size(); }
std::size_t World::tap_count() const { return d_->taps.size(); }
VesselId World::vessel_id(std::size_t i) const {
  if (i >= d_->vessels.size()) throw LiquidError("no vessel " + std::to_string(i));
  return VesselId{static_cast<std::uint32_t>(i)};
}
TapId World::tap_id(std::size_t i) const {
  if (i >= d_->taps.size()) throw LiquidError("no tap " + std::to_string(i));
  return TapId{static_cast<std::uint32_t>(i)};
}
const geometry::Shape& World::shape(VesselId id) const { return *slot(d_->vessels, id, "vessel").def.shape; }
TapDef World::tap(TapId id) const { return slot(d_->taps, id, "tap").def; }
Quanta World::vessel_quanta(VesselId id, KindId k) const {
  const auto& v = slot(d_->vessels, id, "vessel");
  return k < v.contents.size() ? v.contents[k] : 0;
}
const std::vector<LiquidKind>& World::kinds() const { return d_->def.kinds; }
const StepStats& World::last_step_stats() const { return d_->stats; }

VesselState World::vessel(VesselId id) const {
  // The level is solved here, on demand (vessel_cache.cpp): a cache, not state, so this
  // stays a const read (from one thread at a time, as every use of a World).
  auto& v = slot(d_->vessels, id, "vessel");
  update_level(v);
  VesselState s;
  s.name = v.def.name;
  s.held = v.def.held;
  s.pose = v.pose;
  s.velocity = (v.pose.position - v.prev_pose.position) / d_->def.dt;
  s.volume_cc = to_cc(v.total);
  for (Quanta q : v.contents) s.volume_by_kind_cc.push_back(to_cc(q));
  s.level = v.level;
  s.capacity_cc = v.cache.capacity;
  s.displaced_cc = v.displaced;
  s.pour_point = v.pose.position + v.cache.pour_point;
  s.dipped = v.dipped_into >= 0;
  s.submerged = v.submerged;
  if (v.dipped_into >= 0) s.dipped_into = VesselId{static_cast<std::uint32_t>(v.dipped_into)};
  s.pour = v.def.pour;
  if (v.slosh.active) {
    s.surface_normal = (Vec3::UnitY() + v.slosh.slope).normalized();
    s.slosh_angle = std::atan(v.slosh.slope.norm());
    // The level solved at the liquid orientation is the plane's offset along its normal
    // from C; the height above C on the vertical through it is that over n.y (>= cos 45).
    s.level = v.level / s.surface_normal.y();
  }
  return s;
}

ParticleView World::particles() const {
  const auto& p = d_->particles;
  return ParticleView{p.x, p.y, p.z, p.kind, p.quanta};
}

Ledger World::ledger() const {
  Ledger l;
  const std::size_t nk = d_->def.kinds.size();
  l.kinds.resize(nk);
  for (std::size_t k = 0; k < nk; ++k) {
    l.kinds[k].initial = d_->flows[k].initial;
    l.kinds[k].emitted = d_->flows[k].emitted;
    l.kinds[k].drained = d_->flows[k].drained;
    l.kinds[k].spilled = d_->flows[k].spilled;
  }
  for (const auto& v : d_->vessels) {
    for (std::size_t k = 0; k < nk; ++k) l.kinds[k].in_vessels += v.contents[k];
    // Per kind as kept; the totals summed from them, so the two always agree.
    VesselFlow f;
    f.caught_by_kind = v.flow.caught;
    f.poured_out_by_kind = v.flow.poured_out;
    f.inflow_by_kind = v.flow.inflow;
    for (std::size_t k = 0; k < nk; ++k) {
      f.caught += v.flow.caught[k];
      f.poured_out += v.flow.poured_out[k];
      f.inflow += v.flow.inflow[k];
    }
    l.vessels.push_back(std::move(f));
  }
  const auto& p = d_->particles;
  for (std::size_t i = 0; i < p.size(); ++i) l.kinds[p.kind[i]].in_flight += p.quanta[i];
  count_bodies(*d_, l);
  for (const auto& a : l.kinds) {
    l.total.initial += a.initial;
    l.total.emitted += a.emitted;
    l.total.in_vessels += a.in_vessels;
    l.total.in_flight += a.in_flight;
    l.total.in_bodies += a.in_bodies;
    l.total.drained += a.drained;
    l.total.spilled += a.spilled;
  }
  return l;
}

std::vector<Event> World::take_events() {
  std::vector<Event> out;
  out.swap(d_->events);
  return out;
}

std::uint64_t World::script_random_bits() { return d_->script_rng.next(); }
std::uint64_t World::script_random_state() const { return d_->script_rng.state(); }
void World::set_script_random_state(std::uint64_t state) { d_->script_rng = Rng(state); }

std::uint64_t World::state_hash() const {
  Hasher h;
  const auto pose = [&h](const Pose& p) {
    h.add(p.position.x()); h.add(p.position.y()); h.add(p.position.z());
    h.add(p.orientation.theta); h.add(p.orientation.phi); h.add(p.orientation.psi);
  };
  h.add(d_->steps);
  h.add(d_->time_owed);
  h.add(d_->rng.state());
  h.add(d_->disc_rng.state());
  h.add(d_->disc_points.size());
  for (const DiscPoint& q : d_->disc_points) {
    h.add(q.a);
    h.add(q.b);
  }
  const auto& p = d_->particles;
  h.add(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    // A column's previous x and z are its x and z (the arrays do not keep them).
    const bool column = i >= p.column_start && i < d_->classified;
    h.add(p.x[i]); h.add(p.y[i]); h.add(p.z[i]);
    h.add(column ? p.x[i] : p.px[i]); h.add(p.py[i]); h.add(column ? p.z[i] : p.pz[i]);
    h.add(p.kind[i]); h.add(p.quanta[i]);
  }
  for (const auto& v : d_->vessels) {
    pose(v.pose);
    pose(v.prev_pose);
    for (Quanta q : v.contents) h.add(q);
    h.add(v.dipped_into);
    h.add(static_cast<int>(v.submerged));
    h.add(static_cast<int>(v.def.pour));
    for (Quanta q : v.pour_owed) h.add(q);
    // The slosh's state, only where it is not still, so a world whose vessels never moved
    // (or with WorldDef::slosh off) hashes as before issue 17.
    const SloshSlot& s = v.slosh;
    if (s.active || s.ref_velocity != Vec3::Zero()) {
      for (const Vec3* x : {&s.slope, &s.rate, &s.ref_velocity}) {
        h.add(x->x()); h.add(x->y()); h.add(x->z());
      }
    }
  }
  for (const auto& t : d_->taps) {
    h.add(t.carry);
    h.add(t.per_step);
    h.add(static_cast<int>(t.def.on));
  }
  for (const auto& f : d_->flows) {
    h.add(f.initial); h.add(f.emitted); h.add(f.drained); h.add(f.spilled);
  }
  // Last, and only where there are any: a world without a body hashes as before issue 19.
  hash_bodies(*d_, h);
  return h.value();
}

}  // namespace pourlab::liquid
