#pragma once
// The public face of engine/liquid: the paper's world (docs/model.md sections 1 and 3). Liquid is
// either falling particles (position Verlet (1)) or volume at rest in a vessel; taps emit
// particles, vessels catch them (6)-(7), dip into each other (8)-(16) and pour out what
// exceeds their capacity (17)-(18).
//
// Guarantees (docs/liquid.md derives and measures them):
// * Exact ledger. Every amount of liquid is an integer number of quanta (1 quantum =
//   1e-9 cc); particles carry quanta, vessels hold quanta per liquid kind, and every
//   transfer moves quanta from one account to another. So
//     initial + emitted == in_vessels + in_flight + in_bodies + drained + spilled
//   holds exactly, per kind, after every step. Fractional particles are carried (a tap or a
//   vessel keeps the sub-particle remainder until it makes a whole particle).
// * Determinism. Nothing here reads a clock, a file or a device; random numbers come from the
//   world's own seeded generator (splitmix64, the same on every platform). Same inputs, same
//   seed, same binary => same state_hash().
// * No tunnelling. Catching is a swept test of each particle's path in the vessel's moving
//   frame, so a cup at 10 m/s still catches the stream and never lets it through its wall;
//   particles that hit a vessel's outside run off it.
// * The world is a value: copy it to snapshot it.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/random.hpp"
#include "geometry/geometry.hpp"

namespace pourlab::liquid {

using Vec3 = geometry::Vec3;
using Pose = geometry::Pose;

/// Amount of liquid in fixed point: 1 quantum = 1e-9 cc. int64 holds 9.2e9 cc.
using Quanta = std::int64_t;
inline constexpr Quanta kQuantaPerCc = 1'000'000'000;
inline constexpr double to_cc(Quanta q) { return static_cast<double>(q) * 1e-9; }
/// Rounds to the nearest quantum (only for inputs: initial contents, rates).
Quanta to_quanta(double cc);

/// A liquid error that is the caller's fault (a bad definition, a stale id, an unknown
/// name). An InputError, so the command line reports it as bad input (exit 2).
class LiquidError : public InputError {
 public:
  using InputError::InputError;
};

/// The resources a world never exceeds, checked where each is made (docs/sandbox.md,
/// "Limits"): particles in flight (the arrays they live in: about 33 bytes each, 66 MB at
/// the cap, with the step's scratch about twice that), vessels and taps.
inline constexpr std::size_t kMaxLiveParticles = 2'000'000;
inline constexpr std::size_t kMaxVessels = 10'000;
inline constexpr std::size_t kMaxTaps = 1'000;

/// A world that would pass one of the limits above. Names the tap or vessel whose emission
/// it was (`source`, its index), so the caller can point at what made it.
class LimitError : public LiquidError {
 public:
  enum class Source { none, tap, vessel };
  LimitError(const std::string& what, Source made_by, std::size_t made_by_index)
      : LiquidError(what), source(made_by), index(made_by_index) {}
  Source source;
  std::size_t index;
};

/// Opaque handles: the slot's index. A world never removes a vessel or a tap, so an id stays
/// good as long as its world (and names the same vessel in a copy of it, which is how a
/// snapshot works); there is nothing stale to catch and no generation to carry. An index past
/// the world's vessels, or a default-constructed id (invalid), throws LiquidError.
struct VesselId {
  static constexpr std::uint32_t kNone = 0xffffffffU;
  std::uint32_t index = kNone;
  bool valid() const { return index != kNone; }
  friend bool operator==(VesselId, VesselId) = default;
};
struct TapId {
  static constexpr std::uint32_t kNone = 0xffffffffU;
  std::uint32_t index = kNone;
  bool valid() const { return index != kNone; }
  friend bool operator==(TapId, TapId) = default;
};
/// A flowing body (BodyDef below), like a vessel's id.
struct BodyId {
  static constexpr std::uint32_t kNone = 0xffffffffU;
  std::uint32_t index = kNone;
  bool valid() const { return index != kNone; }
  friend bool operator==(BodyId, BodyId) = default;
};
/// Liquid kinds are small indices in the order they were added (0 = the first kind).
using KindId = std::uint8_t;
inline constexpr int kMaxKinds = 255;

struct LiquidKind {
  std::string name = "water";
  std::array<float, 3> colour{0.35f, 0.55f, 0.95f};  // linear RGB in [0, 1], for drawing
  /// Dynamic viscosity (mPa s) and density (g/cm^3); the defaults are water at 20 C (CRC
  /// Handbook of Chemistry and Physics). Their ratio, the kinematic viscosity, sets the
  /// slosh damping (docs/slosh.md). Both finite and > 0.
  double viscosity = 1.002;
  double density = 0.998;
};
/// nu = mu / rho in cm^2/s (1 mPa s over 1 g/cm^3 is 0.01 cm^2/s).
inline double kinematic_viscosity(const LiquidKind& k) { return 0.01 * k.viscosity / k.density; }
/// Water's at 20 C, the default kind's (0.01004 cm^2/s).
inline const double kWaterKinematicViscosity = kinematic_viscosity(LiquidKind{});
/// The built-in kinds with their physics at 20 C (docs/slosh.md, "Liquid kinds" cites each):
/// water, milk, oil, syrup, honey. None for another name.
std::optional<LiquidKind> builtin_kind(const std::string& name);
/// Their names, in that order.
const std::vector<std::string>& builtin_kind_names();

struct WorldDef {
  double dt = 1.0 / 120.0;           // fixed simulation step (s)
  int max_catch_up_steps = 8;        // advance() never takes more steps than this per call
  Vec3 gravity{0.0, -981.0, 0.0};    // cm/s^2
  double particles_per_cc = 10.0;    // N; each particle carries round(1e9 / N) quanta
  double kill_height = -100.0;       // world y (cm): particles below are removed as drained
  bool has_floor = false;            // a table top at floor_height: particles reaching it
  double floor_height = 0.0;         //   from above outside every vessel land there and count
                                     //   as spilled; liquid poured below it falls on to the
                                     //   kill height (drained)
  std::uint64_t seed = 1;
  double spread = 0.0;               // R: each step adds a uniform random offset in
                                     //   [-spread, spread]^3 cm to each falling particle
  std::vector<LiquidKind> kinds{LiquidKind{}};  // at least one
  bool swept_catch = true;           // false: the paper's point test (caught if it ends
                                     //   inside the cavity; walls do not stop particles),
                                     //   kept only to measure what the swept test saves
  bool vertical_columns = true;      // particles falling straight down (no horizontal
                                     //   motion, gravity vertical, no spread) clear of every
                                     //   vessel move by their heights alone; false: every
                                     //   particle takes the general pass (the same motion,
                                     //   kept to test and measure the shortcut)
  bool audit_every_step = false;     // recount the ledger from the particles and vessels
                                     //   after every step; throws std::logic_error on a drift
  bool sleep_still_vessels = true;   // a vessel standing still with nothing arriving costs
                                     //   no per-step work (docs/liquid.md, "Still vessels");
                                     //   false: every stage visits every vessel (the same
                                     //   results, kept to test and measure the sleeping)
  bool slosh = true;                 // the resting liquid's surface sloshes (docs/slosh.md):
                                     //   its plane tilts with the vessel's accelerations;
                                     //   false: always level, exactly as before issue 17
};
/// The defaults above: 1/120 s, 981 cm/s^2 down, N = 10, one kind "water".
WorldDef default_world_def();

/// Seed of the task script's stream (Lua's math.random) for a world seeded with `seed`: a
/// second splitmix64 stream, apart from the particles', so a script drawing numbers never
/// moves the liquid, and the same seed always gives the script the same numbers.
inline std::uint64_t script_stream_seed(std::uint64_t seed) { return mix64(seed ^ 0x5c1e7a3b9d2f4c61ULL); }

/// How a vessel pours what it holds above its capacity (17)-(18).
enum class PourModel {
  instant,  // the paper: the whole excess leaves in one step
  weir,     // a finite rate from the head above the pour point (sharp-crested weir law)
};
/// "instant" / "weir"; throws LiquidError naming the valid values otherwise.
PourModel parse_pour_model(const std::string& name);
const char* pour_model_name(PourModel m);
/// The weir law's discharge coefficient Cd fitted to the reference pour (lip_flow.hpp says
/// why it is above the textbook 0.6; docs/pour-realism.md gives the fit).
inline constexpr double kLipDischargeCoefficient = 0.74;

struct VesselDef {
  std::string name = "vessel";
  std::shared_ptr<const geometry::Shape> shape;  // required
  Pose pose;
  bool held = false;                        // moved by the hand (input); informational
  std::vector<double> contents_cc;          // initial liquid per kind (index = KindId)
  PourModel pour = PourModel::instant;
  double discharge_coefficient = 0.6;       // Cd of the weir law, 0.58-0.62 in practice
};
VesselDef default_vessel_def();

struct TapDef {
  std::string name = "tap";
  Vec3 position{0.0, 30.0, 0.0};   // centre of the nozzle (world, cm)
  Vec3 direction{0.0, -1.0, 0.0};  // normalised when added
  double radius = 0.5;             // particles start uniformly over this disc (cm)
  double speed = 0.0;              // initial speed along direction (cm/s)
  double rate_cc_s = 10.0;         // volume per second while on
  KindId kind = 0;
  bool on = true;
};
TapDef default_tap_def();

// --- flowing bodies (issue 19; docs/flow.md) ------------------------------------------------
// The third state of liquid: water that moves on its own (a channel, a sink basin, a round
// pot) as a height field over a regular grid, the shallow-water equations solved by a
// finite-volume scheme (docs/flow.md derives it and its stability condition). Its liquid is
// quanta per cell and kind, so the ledger stays exact; a world without a body is exactly
// the world before issue 19.

/// The cells of a body whose centres lie in [x0, x1] x [z0, z1] (world cm).
struct BodyRegion {
  double x0 = 0, x1 = 0, z0 = 0, z1 = 0;
};
/// Initial liquid: the cells of `where` filled to a surface `level` cm above the basin's
/// floor (origin.y); cells whose bed is at or above it stay dry.
struct BodyFill {
  BodyRegion where;
  double level = 0;
  KindId kind = 0;
};
/// A spring: `rate_cc_s` of kind `kind` appears at rest in the cells of `where`, split evenly
/// (counted as emitted, like a tap's).
struct BodyInflow {
  std::string name = "inflow";
  BodyRegion where;
  double rate_cc_s = 0;
  KindId kind = 0;
  bool on = true;
};
/// A free overfall: liquid leaves over every open edge face of the basin on `side` (a brink
/// where the flow turns critical, docs/flow.md); what leaves is drained. A weir is a raised
/// bed (BodyDef::bed) before it.
enum class BodySide { x_min, x_max, z_min, z_max };
struct BodyOutflow {
  BodySide side = BodySide::x_max;
};
struct BodyDef {
  std::string name = "body";
  Vec3 origin{0.0, 0.0, 0.0};  // the basin's corner at its lowest x and z; y = its floor
  int nx = 32, nz = 8;         // cells along x and z (1..1024 each)
  double cell = 1.0;           // cell size (cm), square cells
  bool round = false;          // a round pot: only the cells whose centres lie in the
                               //   ellipse inscribed in the rectangle (others are wall)
  std::vector<double> bed;     // bed height above the floor per cell (cm), index i + nx * j;
                               //   empty: a flat floor
  std::vector<BodyFill> contents;
  std::vector<BodyInflow> inflows;
  std::vector<BodyOutflow> outflows;
};
/// A body's liquid at a point (world x, z): zero depth and velocity outside it or where dry.
struct BodySample {
  bool inside = false;          // over a cell of the body
  double depth = 0;             // cm of liquid above the bed
  double surface = 0;           // world y of its surface (the bed's where dry)
  double u = 0, w = 0;          // depth-averaged velocity along x and z (cm/s)
  std::vector<double> fractions;  // per kind (index = KindId); all 0 where dry
};
struct BodyState {
  std::string name;
  int nx = 0, nz = 0;
  double cell = 0;
  Vec3 origin = Vec3::Zero();
  double volume_cc = 0;
  std::vector<double> volume_by_kind_cc;
  double max_depth = 0;        // over its cells (cm)
  int substeps = 0;            // the last step's sub-steps (its stability condition)
};

/// What happened during one step, aggregated per vessel and kind of event.
enum class EventType {
  caught,      // vessel caught volume_cc from falling particles
  poured,      // vessel emitted volume_cc as particles at its pour point
  overflowed,  // vessel's contents rose above its capacity (once per crossing)
  spilled,     // volume_cc landed on the floor outside every vessel (vessel invalid)
  drained,     // volume_cc fell below the kill height (vessel invalid)
  dipped,      // vessel started to touch the liquid of `other`
  undipped,    // vessel left the liquid of `other`
  inflow,      // volume_cc flowed from `other` into the dipped vessel
  submerged,   // vessel went fully under the liquid of `other` (filled)
};
const char* event_name(EventType t);

struct Event {
  EventType type = EventType::caught;
  VesselId vessel;
  VesselId other;
  double volume_cc = 0.0;
  double time_s = 0.0;  // simulation time at the end of the step
  std::uint64_t step = 0;
};

struct VesselState {
  std::string name;
  bool held = false;
  Pose pose;
  Vec3 velocity = Vec3::Zero();     // of C, from the last two poses (cm/s)
  double volume_cc = 0.0;           // total liquid held
  std::vector<double> volume_by_kind_cc;
  double level = 0.0;               // H above C (cm), of the liquid plus what others displace
  double capacity_cc = 0.0;         // Vm at this orientation
  double displaced_cc = 0.0;        // U: volume vessels dipped into this one displace
  Vec3 pour_point = Vec3::Zero();   // F in world coordinates (C + F)
  bool dipped = false;              // touching another vessel's liquid
  bool submerged = false;           // filled under another vessel's surface (not drawn)
  VesselId dipped_into;             // invalid unless dipped
  PourModel pour = PourModel::instant;
  /// The liquid's surface plane (docs/slosh.md): its normal (world; up while it is still)
  /// and its tilt from level (rad). `level` is the plane's height above C along world y at
  /// C's x and z: the plane is n . (p - C - (0, level, 0)) = 0.
  Vec3 surface_normal = Vec3::UnitY();
  double slosh_angle = 0.0;
};

/// Structure-of-arrays view of the falling particles, valid until the next mutation.
struct ParticleView {
  std::span<const float> x, y, z;      // current positions (world, cm)
  std::span<const KindId> kind;
  std::span<const Quanta> quanta;      // liquid each particle carries
  std::size_t size() const { return x.size(); }
};

/// One column set of the ledger, in quanta (exact) with cc helpers.
struct LedgerAccount {
  Quanta initial = 0;     // in vessels at the start
  Quanta emitted = 0;     // by taps
  Quanta in_vessels = 0;
  Quanta in_flight = 0;   // in particles
  Quanta in_bodies = 0;   // in flowing bodies (zero in a world without one)
  Quanta drained = 0;     // below the kill height, and out of a body's outflows
  Quanta spilled = 0;
  /// (initial + emitted) - (in_vessels + in_flight + in_bodies + drained + spilled): zero by
  /// construction.
  Quanta error() const { return initial + emitted - (in_vessels + in_flight + in_bodies + drained + spilled); }
  /// |error| / max(1, initial + emitted).
  double relative_error() const;
};

struct VesselFlow {
  Quanta caught = 0;      // from particles, over the world's life
  Quanta poured_out = 0;  // as particles at the pour point
  Quanta inflow = 0;      // from the vessel or flowing body it was dipped into
  // The same per liquid kind (index = KindId); the totals above are their sums.
  std::vector<Quanta> caught_by_kind, poured_out_by_kind, inflow_by_kind;
};

/// A flowing body's flows over the world's life: what its inflows brought (emitted) and
/// what left over its outflows (drained), per kind, and their sums.
struct BodyFlow {
  Quanta inflow = 0, outflow = 0;
  Quanta caught = 0;  // falling particles that joined it
  Quanta drawn = 0;   // taken in by vessels dipped in it (their VesselFlow::inflow)
  std::vector<Quanta> inflow_by_kind, outflow_by_kind, caught_by_kind, drawn_by_kind;
};

/// Recounted from the particles, vessels and bodies themselves (not from running totals),
/// so a drift would show.
struct Ledger {
  std::vector<LedgerAccount> kinds;  // index = KindId
  LedgerAccount total;
  std::vector<VesselFlow> vessels;   // index = VesselId::index
  std::vector<BodyFlow> bodies;      // index = BodyId::index
};

/// The named stages of one step, in order (docs/architecture.md, "One step"). `flow` runs
/// (and is observed) only in a world with a flowing body.
enum class Stage { move, catch_particles, dip, overflow, taps, flow };
inline constexpr int kStageCount = 6;
const char* stage_name(Stage s);  // "move", "catch", "dip", "overflow", "taps", "flow"

/// Timing hook: the world calls begin/end around each stage; the caller reads its clock
/// (the world never does).
class StageObserver {
 public:
  virtual ~StageObserver() = default;
  virtual void begin(Stage s) = 0;
  virtual void end(Stage s) = 0;
};

/// Counters of the last step (no timing: that is the observer's business).
struct StepStats {
  std::size_t particles = 0;         // falling at the end of the step
  std::size_t broad_candidates = 0;  // particle-vessel pairs given the detailed test
  std::size_t caught = 0, ran_off = 0, emitted = 0, removed = 0;
  std::size_t columns = 0;           // moved by their heights alone (WorldDef::vertical_columns)
  int dip_solver_evaluations = 0;    // v/v+ evaluations of the dip solver this step
};

struct WorldData;  // the state; a value (copyable)

class World {
 public:
  /// Checks def (dt > 0, N > 0, 1..255 kinds, finite numbers) and throws LiquidError.
  explicit World(WorldDef def = default_world_def());
  World(const World&);
  World& operator=(const World&);
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  ~World();

  // --- building ------------------------------------------------------------------------
  KindId add_kind(const LiquidKind& kind);
  VesselId add_vessel(const VesselDef& def);
  TapId add_tap(const TapDef& def);
  /// A flowing body; checks the definition (grid, regions inside it, kinds, rates) and
  /// throws LiquidError naming the body and the field. Needs gravity along -y.
  BodyId add_body(const BodyDef& def);
  /// Id by name; invalid id if there is none.
  VesselId find_vessel(const std::string& name) const;
  TapId find_tap(const std::string& name) const;

  // --- driving -------------------------------------------------------------------------
  /// The pose the vessel reaches at the end of the next step (step) or of the next
  /// advance (interpolated over its steps). Its velocity follows from successive poses.
  void set_pose(VesselId v, const Pose& pose);
  void set_tap(TapId t, bool on);
  void set_tap_rate(TapId t, double rate_cc_s);
  void set_pour_model(VesselId v, PourModel m);
  /// A body's inflow on or off, and its rate (cc/s, in [0, 1e7]).
  void set_body_inflow(BodyId b, std::size_t inflow, bool on, double rate_cc_s);
  /// Emits one particle (one particle's worth of quanta) now, counted as emitted like a
  /// tap's: scenes and tests use it to start with liquid already in flight.
  void emit_particle(const Vec3& position, const Vec3& velocity, KindId kind = 0);

  /// One fixed step of def().dt.
  void step(StageObserver* observer = nullptr);
  /// Adds frame_dt to the time owed and takes the whole steps due, at most
  /// max_catch_up_steps (the rest of a hitch is dropped, not owed). Vessel poses set since
  /// the last call are interpolated over the steps. Returns the steps taken.
  int advance(double frame_dt, StageObserver* observer = nullptr);

  // --- queries -------------------------------------------------------------------------
  const WorldDef& def() const;
  double time() const;                // simulation time (s) = steps * dt
  std::uint64_t step_count() const;
  Quanta quanta_per_particle() const;
  std::size_t vessel_count() const;
  std::size_t tap_count() const;
  VesselId vessel_id(std::size_t index) const;
  TapId tap_id(std::size_t index) const;
  VesselState vessel(VesselId v) const;
  const geometry::Shape& shape(VesselId v) const;
  TapDef tap(TapId t) const;
  Quanta vessel_quanta(VesselId v, KindId k) const;
  std::size_t body_count() const;
  BodyId body_id(std::size_t index) const;
  BodyId find_body(const std::string& name) const;
  BodyState body(BodyId b) const;
  /// The definition it was made from (inflows as last set).
  BodyDef body_def(BodyId b) const;
  /// The body's liquid over world (x, z) (the cell there; bilinear would smooth a dam's
  /// front that the scheme keeps sharp).
  BodySample sample_body(BodyId b, double x, double z) const;
  /// Depth (cm) of every cell, index i + nx * j (0 for wall cells).
  std::vector<double> body_depths(BodyId b) const;
  Quanta body_quanta(BodyId b, KindId k) const;
  const std::vector<LiquidKind>& kinds() const;
  ParticleView particles() const;
  Ledger ledger() const;
  /// Events since the last call (cleared by it), in the order they happened.
  std::vector<Event> take_events();
  const StepStats& last_step_stats() const;
  /// FNV-1a over everything that evolves: time, particles, vessels, taps, generator state.
  std::uint64_t state_hash() const;

  // --- the task script's random numbers -----------------------------------------------------
  /// 64 random bits of the world's script stream (Lua's math.random draws here), seeded from
  /// the world's seed by script_stream_seed (random.hpp) and kept apart from the particles'
  /// stream, so a script's draws never move the liquid. Copied with the world; left out of
  /// state_hash(), since a draw matters only through what the script then does, which the
  /// hash sees.
  std::uint64_t script_random_bits();
  std::uint64_t script_random_state() const;
  /// Continues a stream begun before the world was made (draws in setup before add_*).
  void set_script_random_state(std::uint64_t state);

 private:
  std::unique_ptr<WorldData> d_;
};

}  // namespace pourlab::liquid
