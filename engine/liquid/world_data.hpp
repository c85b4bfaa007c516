#pragma once
// The world's state, private to engine/liquid. A plain value: copying it snapshots the world
// (shapes and their derived catch geometry are immutable and shared).
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/hash.hpp"
#include "liquid/broad_phase.hpp"
#include "liquid/catch_shape.hpp"
#include "liquid/flow_body.hpp"
#include "liquid/liquid.hpp"
#include "liquid/particles.hpp"
#include "liquid/random.hpp"
#include "liquid/slosh.hpp"
#include "liquid/vessel_set.hpp"

namespace pourlab::liquid {

/// Values of a vessel at its current pose (derived again only when it turns: below).
struct VesselPoseCache {
  geometry::Mat3 rot = geometry::Mat3::Identity();       // at the end of the step
  geometry::Mat3 prev_rot = geometry::Mat3::Identity();  // at its start
  double capacity = 0;       // Vm (cc)
  Vec3 pour_point = Vec3::Zero();  // F relative to C (world axes)
  double lowest_outer = 0;   // world y of the outer body's lowest point, relative to C
  // What the values above, and the vessel's level, were derived from: while a vessel does
  // not turn they are not derived again (refresh_cache), and the level not while its
  // volume stays too (update_level, asked only by World::vessel()). Exact compares, so a
  // reused value is the one a fresh derivation would give, bit for bit.
  std::optional<geometry::Orientation> derived_for;  // none yet: derive
  struct LevelInput {
    geometry::Orientation orientation;
    double volume = 0;  // contents + U (cc)
    bool operator==(const LevelInput&) const = default;
  };
  std::optional<LevelInput> level_for;
  // The liquid's orientation (docs/slosh.md): the vessel's, turned so that the sloshing
  // plane is level, and the capacity and pour point (world axes, relative to C) there. The
  // overflow stage pours from these; with a still surface they are the values above.
  geometry::Orientation liquid = {};
  double liquid_capacity = 0;
  Vec3 liquid_pour_point = Vec3::Zero();
  geometry::Orientation prev_liquid = {};  // at the start of the step it was derived in
  std::uint64_t liquid_step = ~std::uint64_t{0};  // that step (run_step's count), or none
};

/// A vessel's sloshing surface (slosh_vessels.cpp): the state of (S) and the mode it uses.
struct SloshSlot {
  Vec3 slope = Vec3::Zero();         // horizontal (world): normal = normalize(up + slope)
  Vec3 rate = Vec3::Zero();          // d slope / dt (1/s)
  Vec3 ref_velocity = Vec3::Zero();  // of the surface centre's vessel-fixed point last step
  bool active = false;               // slope or rate non-zero
  // The mode for a quantised (orientation, volume): a pure function of the key, so it is
  // the same whichever steps asked (the sleeping and the never-sleeping world agree).
  std::array<std::int64_t, 5> mode_key{};
  bool has_mode = false;
  SloshMode mode;
};

/// A vessel's flows over the world's life, per kind (index = KindId); the ledger's totals
/// are their sums (World::ledger).
struct KindFlows {
  std::vector<Quanta> caught, poured_out, inflow;
  void resize(std::size_t kinds) {
    caught.resize(kinds, 0);
    poured_out.resize(kinds, 0);
    inflow.resize(kinds, 0);
  }
};

struct VesselSlot {
  VesselDef def;
  std::shared_ptr<const CatchShape> catch_shape;
  Pose pose, prev_pose;
  Pose frame_start;          // pose when the pending target was set (for advance)
  Pose target;
  bool has_target = false;
  std::vector<Quanta> contents;  // per kind; invariant: sum == total
  Quanta total = 0;
  VesselPoseCache cache;
  SloshSlot slosh;
  // Dipping: what vessels dipped into this one displace, and this one's relation.
  double displaced = 0;      // U (cc)
  double level = 0;          // H (cc) of contents + U
  int dipped_into = -1;      // index of the vessel whose liquid this one touches
  bool submerged = false;
  bool over_capacity = false;
  std::vector<Quanta> pour_owed;  // per kind: poured by the pour model but not yet a whole
                                 //   particle; invariant pour_owed[k] <= contents[k]
  KindFlows flow;
  // This step's amounts, turned into events at the end of the step.
  Quanta step_caught = 0, step_poured = 0, step_inflow = 0;
};

/// A point of the unit disc (a tap's nozzle, in units of its radius).
struct DiscPoint {
  double a, b;
};

/// A tap's draws for one birth: the point (a, b) of its unit disc and the moment tau (s)
/// of the step.
struct BirthDraw {
  double a, b, tau;
};

struct TapSlot {
  TapDef def;
  Quanta per_step = 0;  // quanta owed per step at the current rate
  Quanta carry = 0;     // owed but not yet a whole particle; not yet emitted
};

/// Running totals of the ledger's flows per kind (the stocks are recounted).
struct FlowTotals {
  Quanta initial = 0, emitted = 0, drained = 0, spilled = 0;
};

/// A cell of the dip stage's grid (cells twice the largest vessel radius across).
struct DipCell {
  std::int64_t x, y, z;
  bool operator==(const DipCell&) const = default;
};
struct DipCellHash {
  std::size_t operator()(const DipCell& k) const {
    return static_cast<std::size_t>((static_cast<std::uint64_t>(k.x) * 0x9e3779b97f4a7c15ull) ^
                                    (static_cast<std::uint64_t>(k.y) * 0xc2b2ae3d27d4eb4full) ^
                                    (static_cast<std::uint64_t>(k.z) * 0x165667b19e3779f9ull));
  }
};

/// What the dip stage keeps from step to step (dip_vessels.cpp): which vessel's cavity holds
/// each vessel's lowest body point depends only on poses, so it is found again only for the
/// vessels a move can have changed it for.
struct DipState {
  bool stale = true;             // find it again for every vessel (vessels were added)
  std::vector<int> pot;          // per vessel: the first vessel holding it, or -1
  std::vector<Vec3> where;       // per vessel: its position when `pot` was found
  VesselSet in_a_pot;            // pot >= 0
  VesselSet related;             // dipped_into >= 0 or submerged after the last step
  std::vector<std::uint32_t> pots;  // vessels with members after the last step (displaced set)
  double cell = 1.0;             // the grid's cell size
  std::unordered_map<DipCell, std::vector<int>, DipCellHash> grid;  // more than kPairwise vessels
  std::vector<DipCell> cell_of;  // per vessel: its cell in `grid`
  VesselSet scratch;             // the vessels whose pot a step finds again
  std::vector<int> near;         // scratch: candidates, ascending
  std::vector<std::uint8_t> contact;  // scratch per vessel: 1 touching its pot's liquid, 2 submerged
};

struct WorldData {
  WorldDef def;
  Quanta qpp = 0;          // quanta per particle
  double dt2 = 0;          // dt^2
  double time_owed = 0;    // advance(): simulated time due but not yet stepped
  std::uint64_t steps = 0;
  Rng rng;
  Rng disc_rng;                        // the taps' nozzle points (run_taps.cpp)
  std::vector<DiscPoint> disc_points;  // drawn from it and kept, not yet used
  Rng script_rng;  // Lua's math.random (World::script_random_bits); not in the hash
  Particles particles;
  std::vector<VesselSlot> vessels;
  std::vector<TapSlot> taps;
  // Names to indices, so adding the n-th vessel or tap finds a clash at once (a scan per
  // add made 10,000 vessels quadratic). Names are unique and never change.
  std::unordered_map<std::string, std::uint32_t> vessel_names, tap_names;
  std::vector<FlowTotals> flows;  // per kind
  std::vector<Event> events;
  StepStats stats;
  // The particle pass's per-step state (catch_particles.hpp): rebuilt every step.
  BroadPhase broad;
  float catch_low = 0, catch_floor = 0;  // below catch_low a particle is tested for removal
  std::vector<Quanta> step_catch;        // caught this step, [vessel * kinds + kind]
  std::vector<int> scratch_candidates;
  // The columns (column_particles.cpp): slots below `classified` have been sorted into
  // columns or the general flight, against the grid of generation `columns_grid`.
  std::size_t classified = 0;
  std::uint64_t columns_grid = ~std::uint64_t{0};
  std::vector<BirthDraw> scratch_births;     // run_taps: one tap's draws of a step
  std::vector<std::uint8_t> scratch_answers;  // sort_columns: qualifies or not, per slot
  Quanta step_spilled = 0, step_drained = 0;
  // Still vessels (docs/liquid.md, "Still vessels"): a vessel that stands still with a
  // still surface and nothing arriving costs no per-step work; each stage visits only the
  // vessels in these sets, in index order, and the rest are exactly as the stage would have
  // left them. WorldDef::sleep_still_vessels false puts every vessel in every set.
  VesselSet moving;       // place_vessels visits them: a pending target, moved last step, new
  VesselSet placed;       // visited by place_vessels this step
  VesselSet moved;        // their pose changed this step (bit for bit)
  VesselSet touched;      // contents, displacement or pose changed this step
  VesselSet overflowing;  // over_capacity
  VesselSet caught_into;  // have amounts in step_catch this step
  VesselSet sloshing;     // their surface moves (SloshSlot::active): place_vessels visits them
  std::vector<VesselBounds> catch_bounds;  // per vessel, for its last step's motion
  DipState dip;
  // Flowing bodies (issue 19, flow_bodies.cpp): none in most worlds, and then no stage,
  // ledger column or hash byte of theirs.
  std::vector<FlowBody> bodies;
  std::unordered_map<std::string, std::uint32_t> body_names;
  std::vector<Quanta> scratch_emitted, scratch_drained;  // per kind, one body's step
  float bodies_top = 0;  // the highest body surface (prepare_catch): below it a particle may join one
};

// The stages. The first two are one pass over the particles (particle_pass.cpp): each block
// is moved and catch-tested while it is in cache, and the catch stage settles the result.
void move_and_catch(WorldData& w);
/// Before the pass: keeps the columns exactly the particles that qualify against this
/// step's grid (sorting what was appended since the last pass, and everything when the
/// grid changed).
void sort_columns(WorldData& w);
/// The pass over the columns [particles.column_start, size()): Verlet on the heights, then
/// the landing test; a particle that leaves takes the columns' top particle into its slot.
/// Returns the end of the live columns (the arrays are not yet truncated).
std::size_t move_columns(WorldData& w);
void settle_catches(WorldData& w);
void dip_vessels(WorldData& w);
void overflow_vessels(WorldData& w);
void run_taps(WorldData& w);
/// Stage "flow": steps every flowing body (flow_bodies.cpp), then lets the vessels dipped in
/// one draw from it (draw_from_bodies.cpp).
void flow_bodies(WorldData& w);
void draw_from_bodies(WorldData& w);
/// The bodies' part of World::ledger() (in_bodies per kind, Ledger::bodies) and of
/// World::state_hash() (nothing without a body).
void count_bodies(const WorldData& w, Ledger& l);
/// A falling particle at (x, y, z) that moved by (dx, dz) this step, over a body's cell and
/// at or below its surface, joins that cell (its quanta, and its horizontal momentum); true
/// if it did. The particle pass asks only below bodies_top.
bool join_body(WorldData& w, float x, float y, float z, float dx, float dz, KindId kind, Quanta quanta);
void hash_bodies(const WorldData& w, Hasher& h);
/// After a vessel's pose for the step is set (place_vessels): advances its sloshing surface
/// one step and derives its liquid orientation (slosh_vessels.cpp).
void slosh_vessel(WorldData& w, std::uint32_t index);

/// Adds q quanta of kind k to a vessel (keeps the total invariant).
inline void vessel_add(VesselSlot& v, KindId k, Quanta q) {
  v.contents[k] += q;
  v.total += q;
}

/// Splits `amount` (<= v.total) of a vessel's contents among its kinds in proportion,
/// exactly: floor shares, then the remainder quanta to the largest remainders (ties to the
/// lower kind). With one kind this is just {amount}.
std::vector<Quanta> proportional_split(const VesselSlot& v, Quanta amount);
/// The same over any account's per-kind contents summing to `total` (a body's cell).
std::vector<Quanta> proportional_split(std::span<const Quanta> contents, Quanta total, Quanta amount);

/// Where a particle at `pos` moving at `vel` was one step ago under gravity: the exact
/// parabola, x(t - dt) = x - v dt + g dt^2 / 2. Position Verlet (1) started from that pair
/// follows the parabola exactly (its local error is zero for constant acceleration); the
/// start pos - v dt it replaced gave the particle an extra v = g dt / 2, so a stream
/// landed g dt t / 2 too far along gravity (1 cm after a 0.24 s fall at 1/120 s).
/// One axis of it: position, velocity and gravity along the axis, dt and dt^2 / 2 (a tap's
/// births take it an axis at a time over all of a step's births, run_taps.cpp).
inline double previous_coordinate(double pos, double vel, double g, double dt, double half_dt2) {
  return pos - vel * dt + half_dt2 * g;
}
inline Vec3 previous_position(const WorldData& w, const Vec3& pos, const Vec3& vel) {
  const double dt = w.def.dt, half_dt2 = 0.5 * w.dt2;
  const Vec3& g = w.def.gravity;
  return {previous_coordinate(pos.x(), vel.x(), g.x(), dt, half_dt2),
          previous_coordinate(pos.y(), vel.y(), g.y(), dt, half_dt2),
          previous_coordinate(pos.z(), vel.z(), g.z(), dt, half_dt2)};
}

/// Velocity (world, cm/s) of the vessel-fixed point at `local` (vessel frame) over the step.
Vec3 point_velocity(const WorldData& w, const VesselSlot& v, const Vec3& local);

}  // namespace pourlab::liquid

namespace pourlab::liquid {
/// Appends an event stamped with the current step (vessel/other -1 = none).
void record_event(WorldData& w, EventType t, int vessel, int other, Quanta q);
}  // namespace pourlab::liquid
