#pragma once
// The Lua face of a task's scene: what `scene`, `vessel` and `tap` values in a task script
// are bound to (wrap_scene.cpp, wrap_vessel.cpp, wrap_tap.cpp, wrap_ledger.cpp). The task
// runtime (game/task/session.*) owns a SceneBinding and the world in it; the bindings only
// check arguments, call the world and push results (docs/architecture.md, "Rules").
//
// Units in Lua are cm, cc, seconds and degrees (docs/conventions.md); the world inside is
// radians. Names are plain and consistent: scene:add_vessel / scene:vessel(name) /
// vessel:volume(kind) / tap:turn_on() -- scripts/README.md documents every one.
#include <array>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <lua.hpp>

#include <stdexcept>

#include "liquid/liquid.hpp"
#include "core/angles.hpp"
#include "core/random.hpp"
#include "script/lua_checks.hpp"

namespace pourlab::script {

/// A mark on a vessel's wall, drawn at the level that holds `volume_cc` upright.
struct MarkSpec {
  int vessel = 0;  // index in the world
  double volume_cc = 0;
  std::string label;
};

/// scene:add_vessel's `graduations`: marks printed on the glass every `step_cc` (drawing only).
struct GraduationSpec {
  int vessel = 0;  // index in the world
  double step_cc = 0;
};

/// scene:add_place: a spot on the floor or counter drawn as a ring with its label, where the
/// task wants a vessel carried or set down (drawing only, like marks; the camera frames it).
struct PlaceSpec {
  std::string name;
  std::string label;             // in the session's language; the name when the task gives none
  liquid::Vec3 position{0, 0, 0};  // the ring's centre (world, cm)
  double radius = 0;             // cm
};

/// A vessel's graduations are at most this many marks: a finer step is refused (it would
/// print a smear, not a scale).
constexpr int kMaxGraduations = 40;

/// When a tap runs: [start, stop) intervals in seconds, in order. Empty = the script
/// turns it on and off itself (tap:turn_on / tap:turn_off clear a schedule).
struct TapSchedule {
  std::vector<std::array<double, 2>> intervals;
  bool on_at(double t) const {
    for (const auto& iv : intervals)
      if (t >= iv[0] && t < iv[1]) return true;
    return false;
  }
  /// The start of the first interval after `t` (s); a negative number when none is left.
  double next_start(double t) const {
    for (const auto& iv : intervals)
      if (iv[0] > t) return iv[0];
    return -1;
  }
};

/// Which tap runs next and when: the scheduled tap whose next interval starts soonest after
/// `t` (the first of them on a tie); tap -1 when no schedule has one left. What the HUD cues
/// (catch's "next" ring), read from the schedules the task set.
struct NextTap {
  int tap = -1;
  double in = 0;  // seconds from t to its start
};
inline NextTap next_tap(const std::vector<TapSchedule>& schedules, double t) {
  NextTap n;
  for (std::size_t i = 0; i < schedules.size(); ++i) {
    const double s = schedules[i].next_start(t);
    if (s >= 0 && (n.tap < 0 || s - t < n.in)) {
      n.tap = static_cast<int>(i);
      n.in = s - t;
    }
  }
  return n;
}

/// A control the task table declares (`controls = {valve = "analog", drop = "button"}`).
struct ControlSpec {
  std::string name;
  bool button = false;
};
/// At most this many controls, of which at most kMaxAnalogControls analog and
/// kMaxButtonControls buttons: what the window can bind (scripts/README.md, "Controls").
inline constexpr int kMaxAnalogControls = 2;
inline constexpr int kMaxButtonControls = 3;

/// A vessel moving by vessel:move_to: from `from` at `start` to `to` at start + seconds,
/// eased (zero speed at both ends). The session sets the pose each step before the world
/// steps, so the motion is swept like the held vessel's.
struct VesselMove {
  int vessel = 0;
  geometry::Pose from, to;
  double start = 0, seconds = 0;
  /// The pose at time t (clamped to the ends).
  geometry::Pose at(double t) const;
};

/// Everything a task script can see and change. The world is made by the first
/// scene:add_vessel / add_tap / add_kind (scene:settings must come before it: gravity,
/// N and the kill height are fixed when a world is made).
struct SceneBinding {
  liquid::WorldDef def = liquid::default_world_def();
  std::unique_ptr<liquid::World> world;  // null until the first add_*
  std::vector<TapSchedule> schedules;    // per tap index
  // Where the task made each tap and vessel ("scripts/tasks/x.lua:12"), per index: a limit
  // the world hits later (particles in flight) is reported at the line that caused it.
  struct ScriptLine {
    std::string file;
    int line = 0;
  };
  std::vector<ScriptLine> tap_lines, vessel_lines;
  std::vector<MarkSpec> marks;
  std::vector<GraduationSpec> graduations;
  std::vector<PlaceSpec> places;
  int held = -1;                          // index of the held vessel; -1 = none
  bool held_changed = false;              // scene:hold since the session last re-anchored
  std::vector<ControlSpec> controls;      // the task's controls, by name (sorted)
  std::vector<double> control_values;     // this step's values, in the order of `controls`
  std::vector<VesselMove> moves;          // vessels moving by move_to (at most one each)
  bool in_setup = true;                   // scene:settings and add_* only while true

  // What the task tells the trainee, in this language where it gives a table of languages
  // (script/language_text.hpp).
  std::string language = "en";
  std::vector<std::string> hud;           // HUD lines, replaced by each scene:hud(...)
  std::vector<std::string> messages;      // messages so far, newest last
  std::optional<std::string> finish;      // scene:finish(reason) asked the session to end

  /// The world, made with `def` when there is none yet.
  liquid::World& ensure_world();
  /// 64 bits for Lua's math.random from the world's script stream. Before the world exists
  /// (a draw in setup before the first add_*) the same stream is begun here from def.seed
  /// and handed to the world when it is made, so where setup draws makes no difference.
  std::uint64_t script_random_bits();
  /// A kind's id by name, adding it to the world (or the def) when new.
  liquid::KindId kind(const std::string& name);
  /// The kind's id by name, or nullopt (queries never add kinds).
  std::optional<liquid::KindId> find_kind(const std::string& name) const;
  /// The vessel's id by world index.
  liquid::VesselId vessel_id(int index) const;

 private:
  std::optional<Rng> script_rng_before_world_;
};

/// The handles script values hold: the binding and a world index (vessels and taps are
/// never removed, so an index stays valid for the binding's life).
struct SceneHandle {
  SceneBinding* scene;
};
struct VesselHandle {
  SceneBinding* scene;
  int index;
};
struct TapHandle {
  SceneBinding* scene;
  int index;
};
struct BodyHandle {  // a flowing body (wrap_body.cpp; docs/flow.md)
  SceneBinding* scene;
  int index;
};
/// Limits of a task's scene beyond the world's own (liquid.hpp's kMax*; docs/sandbox.md,
/// "Limits"): the kill height within 10 m of the origin, the time limit at most an hour.
inline constexpr double kMaxKillDepthCm = 1000;
inline constexpr double kMaxTimeLimitSeconds = 3600;

inline constexpr const char* kSceneType = "Scene";
inline constexpr const char* kVesselType = "Vessel";
inline constexpr const char* kTapType = "Tap";
inline constexpr const char* kBodyType = "Body";

/// Fails on a key of the table at `arg` that is not in `known` (with a "did you mean"): a
/// typo ("postion") must not silently leave a default in place.
void check_fields(lua_State* L, const char* fn, int arg, std::initializer_list<const char*> known);

/// How far from the origin vessel:move_to may send a vessel (cm, each axis), and the
/// longest move (s): within the scene a task can build (docs/sandbox.md, "Limits").
inline constexpr double kMaxMoveCm = 1000;

/// Registers the metatables of scene, vessel and tap values. Once per state.
void open_scene_bindings(lua_State* L);
/// Pushes the `scene` value for `scene` (a full userdata pointing at it; the binding must
/// outlive every use of the state). Stack: +1.
void push_scene(lua_State* L, SceneBinding& scene);
/// Pushes a vessel value (by world index) and a tap value. Stack: +1 each.
void push_vessel(lua_State* L, SceneBinding& scene, int index);
void push_tap(lua_State* L, SceneBinding& scene, int index);
void push_body(lua_State* L, SceneBinding& scene, int index);
/// Pushes the ledger table (cc): emitted, initial, in_vessels, in_flight, drained, spilled,
/// caught, poured, error -- of one kind, or of all when kind is nullopt. Stack: +1.
void push_ledger(lua_State* L, const SceneBinding& scene, std::optional<liquid::KindId> kind);

// One registration per wrap file (wrap_vessel.cpp, wrap_tap.cpp); open_scene_bindings
// calls them.
void register_vessel_type(lua_State* L);
void register_tap_type(lua_State* L);
void register_body_type(lua_State* L);
/// scene:add_body{...} and scene:body(name), methods of the scene kept in wrap_body.cpp.
int scene_add_body(lua_State* L);
int scene_body(lua_State* L);

/// Every binding's body runs through this: guarded() (a C++ exception becomes a Lua error
/// at the script's line) plus the stack-balance guard -- the body returns how many results
/// it pushed, and anything else left on or taken off the stack is a bug in the binding,
/// reported as an error rather than left to corrupt the caller's stack.
template <class Body>
int bound(lua_State* L, const char* fn, Body&& body) {
  const int base = lua_gettop(L);
  return guarded(L, fn, [&] {
    const int n = body();
    if (lua_gettop(L) != base + n)
      throw std::logic_error(std::string("stack unbalanced in the binding (a bug in pourlab, not the script)"));
    return n;
  });
}

}  // namespace pourlab::script
