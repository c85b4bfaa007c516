// The `scene` value of a task script: building the scene in setup (settings, kinds,
// vessels, taps, which vessel is held) and, at any time, time, the ledger, the HUD and
// messages. Thin functions: check arguments, call the world, push results. Each notes the
// stack it leaves; lua_checks raises errors that name the function and the argument.
#include "script/wrap_scene.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <lua.hpp>
#include <set>

#include "core/text_quote.hpp"
#include "core/utf8.hpp"
#include "script/did_you_mean.hpp"
#include "script/language_text.hpp"
#include "script/lua_checks.hpp"
#include "script/lua_userdata.hpp"
#include "script/sandbox.hpp"
#include "script/sandbox_path.hpp"

namespace pourlab::script {

// --- helpers shared by the wrap files --------------------------------------------------------

/// Fails on a key of the table at `arg` that is not in `known`: a typo ("postion") must not
/// silently leave a default in place.
void check_fields(lua_State* L, const char* fn, int arg, std::initializer_list<const char*> known) {
  lua_pushnil(L);
  while (lua_next(L, arg) != 0) {  // Stack: key, value
    bool ok = false;
    std::string key = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : std::string("(") + luaL_typename(L, -2) + ")";
    for (const char* k : known) ok = ok || key == k;
    if (!ok) {
      std::string list;
      for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      const std::vector<std::string_view> names(known.begin(), known.end());
      raise(L, fn, "unknown field '" + key + "' in argument " + std::to_string(arg) + did_you_mean(key, names) +
                       "; the fields are: " + list);
    }
    lua_pop(L, 1);  // Stack: key
  }
}

// --- SceneBinding -------------------------------------------------------------------------

liquid::World& SceneBinding::ensure_world() {
  if (!world) {
    world = std::make_unique<liquid::World>(def);
    if (script_rng_before_world_) world->set_script_random_state(script_rng_before_world_->state());
  }
  return *world;
}

std::uint64_t SceneBinding::script_random_bits() {
  if (world) return world->script_random_bits();
  if (!script_rng_before_world_) script_rng_before_world_.emplace(liquid::script_stream_seed(def.seed));
  return script_rng_before_world_->next();
}

std::optional<liquid::KindId> SceneBinding::find_kind(const std::string& name) const {
  const auto& kinds = world ? world->kinds() : def.kinds;
  for (std::size_t i = 0; i < kinds.size(); ++i)
    if (kinds[i].name == name) return static_cast<liquid::KindId>(i);
  return std::nullopt;
}

namespace {

// Colours of the kinds exercises use beyond the built-in ones (liquid::builtin_kind); any
// other name gets one from its hash, so the same
// name is always drawn alike.
std::array<float, 3> colour_for(const std::string& name) {
  if (name == "stock") return {0.80f, 0.55f, 0.20f};
  if (name == "concentrate") return {0.85f, 0.15f, 0.30f};
  std::uint32_t h = 2166136261u;
  for (unsigned char c : name) h = (h ^ c) * 16777619u;
  return {0.3f + 0.6f * static_cast<float>(h & 0xff) / 255.f, 0.3f + 0.6f * static_cast<float>((h >> 8) & 0xff) / 255.f,
          0.3f + 0.6f * static_cast<float>((h >> 16) & 0xff) / 255.f};
}

}  // namespace

/// A kind named in a script: a built-in one with its physics (water, milk, oil, syrup,
/// honey; docs/slosh.md), or a new name with water's physics and a colour of its own.
liquid::LiquidKind named_kind(const std::string& name) {
  if (auto k = liquid::builtin_kind(name)) return *k;
  liquid::LiquidKind kind;
  kind.name = name;
  kind.colour = colour_for(name);
  return kind;
}

liquid::KindId SceneBinding::kind(const std::string& name) {
  if (auto k = find_kind(name)) return *k;
  liquid::LiquidKind kind = named_kind(name);
  if (world) return world->add_kind(kind);
  if (def.kinds.size() >= static_cast<std::size_t>(liquid::kMaxKinds))
    throw InputError("too many liquid kinds (at most 255)");
  def.kinds.push_back(kind);
  return static_cast<liquid::KindId>(def.kinds.size() - 1);
}

geometry::Pose VesselMove::at(double t) const {
  const double u = seconds > 0 ? std::clamp((t - start) / seconds, 0.0, 1.0) : 1.0;
  // Smoothstep: zero speed at both ends, so the contents do not slosh over at the start.
  const double e = u * u * (3 - 2 * u);
  geometry::Pose p;
  p.position = from.position + (to.position - from.position) * e;
  p.orientation.theta = from.orientation.theta + (to.orientation.theta - from.orientation.theta) * e;
  p.orientation.phi = from.orientation.phi + (to.orientation.phi - from.orientation.phi) * e;
  p.orientation.psi = from.orientation.psi + (to.orientation.psi - from.orientation.psi) * e;
  return u >= 1 ? to : p;
}

liquid::VesselId SceneBinding::vessel_id(int index) const { return world->vessel_id(static_cast<std::size_t>(index)); }

// --- helpers -------------------------------------------------------------------------------

namespace {

SceneBinding& self(lua_State* L, const char* fn) { return *check_udata<SceneHandle>(L, fn, 1, kSceneType).scene; }

void require_setup(lua_State* L, SceneBinding& s, const char* fn) {
  if (!s.in_setup) raise(L, fn, "only in setup(scene): the scene is built before the task starts");
}

/// A field {x, y, z} of the table at `table` (or `fallback` when absent).
liquid::Vec3 field_vec3(lua_State* L, const char* fn, int table, const char* key, const liquid::Vec3& fallback) {
  const int type = push_field(L, table, key);  // Stack: +1
  liquid::Vec3 v = fallback;
  if (type != LUA_TNIL) {
    const auto a = check_number_array(L, fn, lua_gettop(L), key, 3);
    v = {a[0], a[1], a[2]};
  }
  lua_pop(L, 1);
  return v;
}

/// The vessel's shape: a shape string, or an OBJ mesh (PATH or PATH,wall=T) named by the
/// sandbox's path rule (sandbox_path.hpp): relative to assets/ beside scripts/, else to the
/// task's own folder, and never resolving outside those two -- the only files a task names.
std::shared_ptr<const geometry::Shape> shape_from(lua_State* L, const char* fn, const std::string& spec) {
  const Sandbox& box = Sandbox::from(L);
  std::vector<std::filesystem::path> folders{box.scripts_dir().parent_path() / "assets"};
  if (!box.task_dir().empty()) folders.push_back(box.task_dir());
  return geometry::parse_shape(spec, [&](const std::string& mesh) {
    const ScriptPath p = resolve_script_path(mesh, folders);
    if (!p.refused.empty())
      raise(L, fn, "field 'shape': the mesh path " + quote(mesh) + " " + p.refused +
                       " (sandbox: a task names files under assets/ or its own folder only)");
    return p.file.string();
  });
}

/// The script line calling the binding, for messages raised later.
SceneBinding::ScriptLine caller_line(lua_State* L) {
  lua_Debug ar{};
  if (lua_getstack(L, 1, &ar) == 0 || lua_getinfo(L, "Sl", &ar) == 0) return {};
  // The chunk's whole name ("@scripts/tasks/x.lua"), not short_src, which Lua cuts at 60.
  const std::string file = ar.source != nullptr && ar.source[0] == '@' ? ar.source + 1 : ar.short_src;
  return {file, ar.currentline > 0 ? ar.currentline : 0};
}

// --- scene:settings{gravity = 981, particles_per_cc = 10, kill_height = -100, spread = 0,
//                    floor = y} --------------------------------------------------------
int l_settings(lua_State* L) {
  const char* fn = "scene:settings";
  return bound(L, fn, [&] {
    SceneBinding& s = self(L, fn);
    require_setup(L, s, fn);
    check_table(L, fn, 2, "settings");
    check_fields(L, fn, 2, {"gravity", "particles_per_cc", "kill_height", "spread", "floor"});
    liquid::WorldDef def = s.def;  // checked whole, then taken: a bad field changes nothing
    const double g = field_number(L, fn, 2, "gravity", -def.gravity.y());
    if (!(g >= 0 && g <= 1e5)) raise(L, fn, "field 'gravity' must be between 0 and 100000 cm/s^2 (down)");
    def.gravity = {0, -g, 0};
    const double n = field_number(L, fn, 2, "particles_per_cc", def.particles_per_cc);
    if (!(n >= 0.01 && n <= 1000)) raise(L, fn, "field 'particles_per_cc' must be between 0.01 and 1000");
    def.particles_per_cc = n;
    def.kill_height = field_number(L, fn, 2, "kill_height", def.kill_height);
    // Below the kill height particles are drained; a kill height far below the scene keeps
    // every particle falling for ever (docs/sandbox.md, "Limits").
    if (!(def.kill_height >= -kMaxKillDepthCm && def.kill_height <= kMaxKillDepthCm))
      raise(L, fn, "field 'kill_height' must be between -" + std::to_string(static_cast<int>(kMaxKillDepthCm)) +
                       " and " + std::to_string(static_cast<int>(kMaxKillDepthCm)) + " cm");
    const double spread = field_number(L, fn, 2, "spread", def.spread);
    if (!(spread >= 0 && spread <= 10)) raise(L, fn, "field 'spread' must be between 0 and 10 cm");
    def.spread = spread;
    if (push_field(L, 2, "floor") != LUA_TNIL) {
      def.has_floor = true;
      def.floor_height = check_number(L, fn, lua_gettop(L), "floor");
    }
    lua_pop(L, 1);
    // Gravity, N and the kill height are fixed when the world is made.
    if (s.world) raise(L, fn, "must come before the first add_vessel / add_tap / add_kind");
    s.def = def;
    return 0;  // Stack: unchanged
  });
}

// --- scene:add_kind{name = "acid", colour = {r, g, b}} -> name ------------------------------
int l_add_kind(lua_State* L) {
  const char* fn = "scene:add_kind";
  return bound(L, fn, [&] {
    SceneBinding& s = self(L, fn);
    require_setup(L, s, fn);
    check_table(L, fn, 2, "kind");
    check_fields(L, fn, 2, {"name", "colour", "viscosity", "density"});
    const std::string name = field_string(L, fn, 2, "name");
    if (name.empty()) raise(L, fn, "field 'name' must not be empty");
    if (s.find_kind(name)) raise(L, fn, "kind " + quote(name) + " exists already");
    liquid::LiquidKind kind = named_kind(name);
    // Physics (docs/slosh.md): mPa s and g/cm^3, the built-in kind's or water's by default.
    kind.viscosity = field_number(L, fn, 2, "viscosity", kind.viscosity);
    kind.density = field_number(L, fn, 2, "density", kind.density);
    if (!(kind.viscosity > 0 && kind.viscosity <= 1e9)) raise(L, fn, "field 'viscosity' must be in (0, 1e9] mPa s");
    if (!(kind.density > 0 && kind.density <= 1e9)) raise(L, fn, "field 'density' must be in (0, 1e9] g/cm^3");
    if (push_field(L, 2, "colour") != LUA_TNIL) {
      const auto c = check_number_array(L, fn, lua_gettop(L), "colour", 3);
      for (int i = 0; i < 3; ++i) {
        if (!(c[i] >= 0 && c[i] <= 1)) raise(L, fn, "field 'colour' needs three numbers between 0 and 1");
        kind.colour[i] = static_cast<float>(c[i]);
      }
    }
    lua_pop(L, 1);
    s.ensure_world().add_kind(kind);
    lua_pushstring(L, name.c_str());
    return 1;  // Stack: +1 (the name)
  });
}

// --- scene:add_vessel{name, shape, position = {x, y, z}, theta, phi, psi, held,
//                      contents = {kind = cc, ...}, pour_model = "instant"|"weir",
//                      graduations = cc} -> vessel
int l_add_vessel(lua_State* L) {
  const char* fn = "scene:add_vessel";
  return bound(L, fn, [&] {
    SceneBinding& s = self(L, fn);
    require_setup(L, s, fn);
    check_table(L, fn, 2, "vessel");
    check_fields(L, fn, 2, {"name", "shape", "position", "theta", "phi", "psi", "held", "contents", "pour_model",
                               "graduations"});
    liquid::VesselDef def = liquid::default_vessel_def();
    def.name = field_string(L, fn, 2, "name");
    if (def.name.empty()) raise(L, fn, "field 'name' must not be empty");
    liquid::World& w = s.ensure_world();
    if (w.find_vessel(def.name).valid()) raise(L, fn, "a vessel named " + quote(def.name) + " exists already");
    const std::string spec = field_string(L, fn, 2, "shape");
    try {
      def.shape = shape_from(L, fn, spec);
    } catch (const geometry::GeometryError& e) {
      throw InputError(std::string("field 'shape': ") + e.what());
    }
    def.pose.position = field_vec3(L, fn, 2, "position", liquid::Vec3::Zero());
    def.pose.orientation.theta = field_number(L, fn, 2, "theta", 0) * kDegree;
    def.pose.orientation.phi = field_number(L, fn, 2, "phi", 0) * kDegree;
    def.pose.orientation.psi = field_number(L, fn, 2, "psi", 0) * kDegree;
    def.held = field_boolean(L, fn, 2, "held", false);
    if (def.held && s.held >= 0) raise(L, fn, "only one vessel can be held ('" + w.vessel(s.vessel_id(s.held)).name + "' is)");
    if (push_field(L, 2, "pour_model") != LUA_TNIL)
      def.pour = check_choice(L, fn, lua_gettop(L), "pour model", {"instant", "weir"}) == 0 ? liquid::PourModel::instant
                                                                                           : liquid::PourModel::weir;
    lua_pop(L, 1);
    if (push_field(L, 2, "contents") != LUA_TNIL) {  // Stack: contents
      const int c = lua_gettop(L);
      check_table(L, fn, c, "contents");
      lua_pushnil(L);
      while (lua_next(L, c) != 0) {  // Stack: contents, kind, cc
        if (lua_type(L, -2) != LUA_TSTRING) raise(L, fn, "field 'contents' must map kind names to cc, e.g. {water = 100}");
        const std::string kind = lua_tostring(L, -2);
        const double cc = check_number(L, fn, lua_gettop(L), "contents");
        if (cc < 0) raise(L, fn, "field 'contents': " + kind + " must be >= 0 cc");
        const auto k = s.kind(kind);
        if (def.contents_cc.size() <= k) def.contents_cc.resize(k + 1, 0.0);
        def.contents_cc[k] += cc;
        lua_pop(L, 1);  // Stack: contents, kind
      }
    }
    lua_pop(L, 1);  // Stack: as on entry
    double total = 0;
    for (double cc : def.contents_cc) total += cc;
    const double cap = def.shape->capacity(def.pose.orientation);
    if (total > cap + 1e-9)
      raise(L, fn, "field 'contents': " + std::to_string(total) + " cc does not fit; '" + def.name + "' holds " +
                       std::to_string(cap) + " cc as placed");
    // Marks printed on the glass every `graduations` cc (the view draws them): at most
    // kMaxGraduations of them up to the vessel's upright capacity.
    double step = 0;
    if (push_field(L, 2, "graduations") != LUA_TNIL) {
      const double upright = def.shape->capacity(geometry::Orientation{});
      const double finest = upright / kMaxGraduations;
      if (lua_type(L, -1) != LUA_TNUMBER) raise(L, fn, std::string("field 'graduations' must be a step in cc, got ") + luaL_typename(L, -1));
      step = lua_tonumber(L, -1);
      if (!(step >= finest && step <= upright)) {
        char range[120];
        std::snprintf(range, sizeof range, "field 'graduations' must be between %.4g and %.4g cc (at most %d marks on ",
                      finest, upright, kMaxGraduations);
        char got[40];
        std::snprintf(got, sizeof got, "), got %.4g", step);
        raise(L, fn, range + quote(def.name) + got);
      }
    }
    lua_pop(L, 1);
    w.add_vessel(def);
    s.vessel_lines.push_back(caller_line(L));
    const int index = static_cast<int>(w.vessel_count()) - 1;
    if (step > 0) s.graduations.push_back({index, step});
    if (def.held) s.held = index;
    push_vessel(L, s, index);
    return 1;  // Stack: +1 (the vessel)
  });
}

// --- scene:add_tap{name, position, direction, radius, speed, rate, kind, on,
//                   schedule = {{start, stop}, ...}} -> tap -----------------------------------
int l_add_tap(lua_State* L) {
  const char* fn = "scene:add_tap";
  return bound(L, fn, [&] {
    SceneBinding& s = self(L, fn);
    require_setup(L, s, fn);
    check_table(L, fn, 2, "tap");
    check_fields(L, fn, 2, {"name", "position", "direction", "radius", "speed", "rate", "kind", "on", "schedule"});
    liquid::TapDef def = liquid::default_tap_def();
    def.name = field_string(L, fn, 2, "name");
    if (def.name.empty()) raise(L, fn, "field 'name' must not be empty");
    liquid::World& w = s.ensure_world();
    if (w.find_tap(def.name).valid()) raise(L, fn, "a tap named " + quote(def.name) + " exists already");
    def.position = field_vec3(L, fn, 2, "position", def.position);
    def.direction = field_vec3(L, fn, 2, "direction", def.direction);
    if (!(def.direction.norm() > 1e-9)) raise(L, fn, "field 'direction' must not be {0, 0, 0}");
    def.radius = field_number(L, fn, 2, "radius", def.radius);
    if (!(def.radius >= 0 && def.radius <= 100)) raise(L, fn, "field 'radius' must be between 0 and 100 cm");
    def.speed = field_number(L, fn, 2, "speed", def.speed);
    if (!(def.speed >= 0 && def.speed <= 10000)) raise(L, fn, "field 'speed' must be between 0 and 10000 cm/s");
    def.rate_cc_s = field_number(L, fn, 2, "rate", def.rate_cc_s);
    if (!(def.rate_cc_s >= 0 && def.rate_cc_s <= 1e5)) raise(L, fn, "field 'rate' must be between 0 and 100000 cc/s");
    def.kind = s.kind(field_string(L, fn, 2, "kind", "water"));
    def.on = field_boolean(L, fn, 2, "on", true);
    TapSchedule sched;
    if (push_field(L, 2, "schedule") != LUA_TNIL) {  // Stack: schedule
      const int t = lua_gettop(L);
      check_table(L, fn, t, "schedule");
      const auto n = lua_rawlen(L, t);
      for (lua_Unsigned i = 1; i <= n; ++i) {
        lua_rawgeti(L, t, static_cast<lua_Integer>(i));  // Stack: schedule, interval
        if (!lua_istable(L, -1)) raise(L, fn, "field 'schedule' must be a list of {start, stop} in seconds");
        const auto iv = check_number_array(L, fn, lua_gettop(L), "schedule", 2);
        if (!(iv[0] >= 0 && iv[1] > iv[0]))
          raise(L, fn, "field 'schedule': interval " + std::to_string(i) + " must have 0 <= start < stop");
        if (!sched.intervals.empty() && iv[0] < sched.intervals.back()[1])
          raise(L, fn, "field 'schedule': intervals must be in order and not overlap");
        sched.intervals.push_back({iv[0], iv[1]});
        lua_pop(L, 1);  // Stack: schedule
      }
      if (sched.intervals.empty()) raise(L, fn, "field 'schedule' is empty; leave it out to switch the tap yourself");
      def.on = sched.on_at(0.0);
    }
    lua_pop(L, 1);  // Stack: as on entry
    w.add_tap(def);
    s.tap_lines.push_back(caller_line(L));
    s.schedules.push_back(std::move(sched));
    push_tap(L, s, static_cast<int>(w.tap_count()) - 1);
    return 1;  // Stack: +1 (the tap)
  });
}

// --- scene:add_place{name, position = {x, y, z}, radius = 6, label = name}: a spot on the
//     floor or counter drawn as a ring with its label (where to carry or set a vessel down).
//     Drawing only: it changes nothing in the world, and the camera frames it. ------------
int l_add_place(lua_State* L) {
  const char* fn = "scene:add_place";
  return bound(L, fn, [&] {
    SceneBinding& s = self(L, fn);
    require_setup(L, s, fn);
    check_table(L, fn, 2, "place");
    check_fields(L, fn, 2, {"name", "position", "radius", "label"});
    PlaceSpec place;
    place.name = field_string(L, fn, 2, "name");
    if (place.name.empty()) raise(L, fn, "field 'name' must not be empty");
    if (place.name.size() > 60) raise(L, fn, "field 'name' must be at most 60 bytes");
    for (const auto& p : s.places)
      if (p.name == place.name) raise(L, fn, "a place named " + quote(place.name) + " exists already");
    if (s.places.size() >= 16) raise(L, fn, "at most 16 places");
    if (push_field(L, 2, "position") == LUA_TNIL) raise(L, fn, "field 'position' is missing: {x, y, z} in cm");
    lua_pop(L, 1);
    place.position = field_vec3(L, fn, 2, "position", place.position);
    for (int i = 0; i < 3; ++i)
      if (!(std::abs(place.position[i]) <= kMaxMoveCm))
        raise(L, fn, "field 'position' must lie within " + std::to_string(static_cast<int>(kMaxMoveCm)) +
                         " cm of the origin on each axis");
    place.radius = field_number(L, fn, 2, "radius", 6);
    if (!(place.radius >= 0.5 && place.radius <= 100)) raise(L, fn, "field 'radius' must be between 0.5 and 100 cm");
    place.label = place.name;
    if (push_field(L, 2, "label") != LUA_TNIL) {  // Stack: label
      std::string problem;
      auto text = language_text(L, lua_gettop(L), s.language, problem);
      if (!problem.empty()) raise(L, fn, "field 'label' " + problem);
      if (!text)
        raise(L, fn, std::string("field 'label' must be a string or a table of languages (it is a ") +
                         luaL_typename(L, -1) + ")");
      place.label = std::move(*text);
    }
    lua_pop(L, 1);  // Stack: as on entry
    place.label.resize(whole_characters_within(place.label, 60));  // never half a character
    s.places.push_back(std::move(place));
    return 0;  // Stack: unchanged
  });
}

// --- scene:vessel(name) -> vessel; scene:tap(name) -> tap; scene:held() -> vessel|nil ------
int l_vessel(lua_State* L) {
  const char* fn = "scene:vessel";
  return bound(L, fn, [&] {
    SceneBinding& s = self(L, fn);
    const std::string name = check_string(L, fn, 2, "name");
    const auto id = s.world ? s.world->find_vessel(name) : liquid::VesselId{};
    if (!id.valid()) {
      std::string names;
      for (std::size_t i = 0; s.world && i < s.world->vessel_count(); ++i)
        names += (names.empty() ? "" : ", ") + s.world->vessel(s.world->vessel_id(i)).name;
      raise(L, fn, "no vessel named '" + name + "'; the vessels are: " + (names.empty() ? "(none)" : names));
    }
    push_vessel(L, s, static_cast<int>(id.index));
    return 1;  // Stack: +1
  });
}

int l_tap(lua_State* L) {
  const char* fn = "scene:tap";
  return bound(L, fn, [&] {
    SceneBinding& s = self(L, fn);
    const std::string name = check_string(L, fn, 2, "name");
    const auto id = s.world ? s.world->find_tap(name) : liquid::TapId{};
    if (!id.valid()) {
      std::string names;
      for (std::size_t i = 0; s.world && i < s.world->tap_count(); ++i)
        names += (names.empty() ? "" : ", ") + s.world->tap(s.world->tap_id(i)).name;
      raise(L, fn, "no tap named '" + name + "'; the taps are: " + (names.empty() ? "(none)" : names));
    }
    push_tap(L, s, static_cast<int>(id.index));
    return 1;  // Stack: +1
  });
}

int l_held(lua_State* L) {
  const char* fn = "scene:held";
  return bound(L, fn, [&] {
    SceneBinding& s = self(L, fn);
    if (s.held < 0) lua_pushnil(L);
    else push_vessel(L, s, s.held);
    return 1;  // Stack: +1
  });
}

// --- scene:hold(vessel): the input moves this vessel from now on ---------------------------
int l_hold(lua_State* L) {
  const char* fn = "scene:hold";
  return bound(L, fn, [&] {
    SceneBinding& s = self(L, fn);
    const VesselHandle& v = check_udata<VesselHandle>(L, fn, 2, kVesselType, "vessel");
    if (v.scene != &s) raise(L, fn, "argument 2 'vessel' belongs to another scene");
    if (s.held != v.index) s.held_changed = true;
    s.held = v.index;
    // The hand takes it from here: a move_to under way stops where the vessel is.
    std::erase_if(s.moves, [&](const VesselMove& m) { return m.vessel == v.index; });
    return 0;  // Stack: unchanged
  });
}

// --- scene:time() -> seconds; scene:ledger([kind]) -> table -----------------------------------
int l_time(lua_State* L) {
  const char* fn = "scene:time";
  return bound(L, fn, [&] {
    SceneBinding& s = self(L, fn);
    lua_pushnumber(L, s.world ? s.world->time() : 0.0);
    return 1;  // Stack: +1
  });
}

int l_ledger(lua_State* L) {
  const char* fn = "scene:ledger";
  return bound(L, fn, [&] {
    SceneBinding& s = self(L, fn);
    std::optional<liquid::KindId> kind;
    if (!lua_isnoneornil(L, 2)) {
      const std::string name = check_string(L, fn, 2, "kind");
      kind = s.find_kind(name);
      if (!kind) raise(L, fn, "argument 2 'kind': no liquid kind '" + name + "' in this scene");
    }
    s.ensure_world();
    push_ledger(L, s, kind);
    return 1;  // Stack: +1
  });
}

// An argument the trainee reads: a string, or a table of languages in `language`.
std::string check_words(lua_State* L, const char* fn, int arg, const char* name, const std::string& language) {
  std::string problem;
  auto text = language_text(L, arg, language, problem);
  if (!problem.empty()) raise(L, fn, "argument " + std::to_string(arg) + " '" + name + "' " + problem);
  if (!text) arg_error(L, fn, arg, name, "a string or a table of languages");
  return std::move(*text);
}

// --- scene:hud(line, ...): the HUD's lines, replaced by each call; scene:message(text);
//     scene:finish([reason]) ----------------------------------------------------------------
int l_hud(lua_State* L) {
  const char* fn = "scene:hud";
  return bound(L, fn, [&] {
    SceneBinding& s = self(L, fn);
    std::vector<std::string> lines;
    const int n = lua_gettop(L);
    if (n > 17) raise(L, fn, "at most 16 lines");
    for (int i = 2; i <= n; ++i) {
      std::string line = check_words(L, fn, i, "line", s.language);
      if (line.size() > 200) line.resize(200);
      lines.push_back(std::move(line));
    }
    s.hud = std::move(lines);
    return 0;  // Stack: unchanged
  });
}

int l_message(lua_State* L) {
  const char* fn = "scene:message";
  return bound(L, fn, [&] {
    SceneBinding& s = self(L, fn);
    std::string text = check_words(L, fn, 2, "text", s.language);
    if (text.size() > 200) text.resize(200);
    s.messages.push_back(std::move(text));
    if (s.messages.size() > 100) s.messages.erase(s.messages.begin());  // the HUD shows the newest few
    return 0;  // Stack: unchanged
  });
}

int l_finish(lua_State* L) {
  const char* fn = "scene:finish";
  return bound(L, fn, [&] {
    SceneBinding& s = self(L, fn);
    if (s.in_setup) raise(L, fn, "not in setup(scene): the task has not started");
    s.finish = opt_string(L, fn, 2, "reason", "task");
    return 0;  // Stack: unchanged
  });
}

// --- scene:control(name) -> 0..1; scene:pressed(name) -> boolean ------------------------------
/// The declared control `name` of the wanted kind, by index; a message naming the declared
/// ones (with a "did you mean") otherwise.
std::size_t control_index(lua_State* L, const char* fn, const SceneBinding& s, bool button) {
  const std::string name = check_string(L, fn, 2, "name");
  std::vector<std::string_view> names;
  for (std::size_t i = 0; i < s.controls.size(); ++i) {
    if (s.controls[i].name == name) {
      if (s.controls[i].button != button)
        raise(L, fn, "control '" + name + "' is " + (button ? "analog: read it with scene:control" : "a button: read it with scene:pressed"));
      return i;
    }
    names.push_back(s.controls[i].name);
  }
  std::string list;
  for (const auto& c : s.controls) list += (list.empty() ? "" : ", ") + c.name;
  raise(L, fn, "no control named " + quote(name) + did_you_mean(name, names) + "; the task's controls are: " +
                   (list.empty() ? "(none: declare them in the task table, controls = {valve = \"analog\"})" : list));
}

double control_value(const SceneBinding& s, std::size_t i) {
  return i < s.control_values.size() ? s.control_values[i] : 0.0;
}

int l_control(lua_State* L) {
  const char* fn = "scene:control";
  return bound(L, fn, [&] {
    SceneBinding& s = self(L, fn);
    lua_pushnumber(L, control_value(s, control_index(L, fn, s, false)));
    return 1;  // Stack: +1
  });
}

int l_pressed(lua_State* L) {
  const char* fn = "scene:pressed";
  return bound(L, fn, [&] {
    SceneBinding& s = self(L, fn);
    lua_pushboolean(L, control_value(s, control_index(L, fn, s, true)) >= 0.5);
    return 1;  // Stack: +1
  });
}

int l_tostring(lua_State* L) {
  lua_pushstring(L, "scene");
  return 1;
}

}  // namespace

void open_scene_bindings(lua_State* L) {
  static const luaL_Reg methods[] = {
      {"settings", l_settings}, {"add_kind", l_add_kind}, {"add_vessel", l_add_vessel},
      {"add_tap", l_add_tap},   {"add_place", l_add_place}, {"vessel", l_vessel},     {"tap", l_tap},
      {"held", l_held},         {"hold", l_hold},         {"time", l_time},
      {"ledger", l_ledger},     {"hud", l_hud},           {"message", l_message},
      {"finish", l_finish},     {"control", l_control},   {"pressed", l_pressed},
      {"add_body", scene_add_body}, {"body", scene_body},
      {nullptr, nullptr}};
  static const luaL_Reg meta[] = {{"__tostring", l_tostring}, {nullptr, nullptr}};
  register_type<SceneHandle>(L, kSceneType, methods, meta);
  register_vessel_type(L);
  register_tap_type(L);
  register_body_type(L);
}

void push_scene(lua_State* L, SceneBinding& scene) { push_new<SceneHandle>(L, kSceneType, SceneHandle{&scene}); }

}  // namespace pourlab::script
