// The task file's table and the calls into it. Reading the table uses raw gets only (no
// metamethods can run outside a protected call: sandbox.hpp's rules); every call into
// script code goes through Sandbox::call with a context naming the callback.
#include "task/task_script.hpp"

#include <lua.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/angles.hpp"
#include "core/file_io.hpp"
#include "core/hash.hpp"
#include "core/text_quote.hpp"
#include "script/did_you_mean.hpp"
#include "script/language_text.hpp"

namespace pourlab::task {
namespace {

/// The chunk name a message shows: the path relative to the scripts folder's parent when
/// the file lies inside it ("scripts/tasks/catch.lua"), else the path as given.
std::string chunk_name_for(const std::filesystem::path& path, const std::filesystem::path& scripts_dir) {
  std::error_code ec;
  const auto file = std::filesystem::weakly_canonical(path, ec);
  const auto dir = std::filesystem::weakly_canonical(scripts_dir, ec);
  if (!ec) {
    const auto rel = file.lexically_relative(dir);
    if (!rel.empty() && *rel.begin() != "..")
      return (dir.filename() / rel).generic_string();
  }
  return path.generic_string();
}

// Pose fields a demo returns: required position, optional angles (degrees).
double pose_field(lua_State* L, int table, const char* name, bool required, bool& ok, std::string& problem) {
  lua_pushstring(L, name);
  lua_rawget(L, table);
  double v = 0;
  if (lua_isnil(L, -1)) {
    if (required && ok) {
      ok = false;
      problem = std::string("the pose has no '") + name + "' (x, y, z in cm are required)";
    }
  } else if (lua_type(L, -1) != LUA_TNUMBER) {
    if (ok) {
      ok = false;
      problem = std::string("the pose's '") + name + "' is a " + luaL_typename(L, -1) + ", not a number";
    }
  } else {
    v = lua_tonumber(L, -1);
    if (!std::isfinite(v) && ok) {
      ok = false;
      problem = std::string("the pose's '") + name + "' is not finite";
    }
  }
  lua_pop(L, 1);
  return v;
}

// The sandbox's print goes through the console, which caps it and passes it on.
script::SandboxOptions printing_to(script::SandboxOptions options, script::ScriptConsole& console) {
  options.print = [&console](std::string_view line) { console.add(line); };
  return options;
}

}  // namespace

TaskSource read_task_source(const std::filesystem::path& path, const std::filesystem::path& scripts_dir) {
  TaskSource src;
  src.path = path;
  src.chunk_name = chunk_name_for(path, scripts_dir);
  // Under the task file cap, regular files only: /dev/zero or a FIFO as a task is refused
  // with one line, never read until memory runs out or blocked on.
  try {
    src.text = read_file(path, kMaxTaskFileBytes, "task file");
  } catch (const InputError& e) {
    throw InputError(at(path.generic_string(), std::string("cannot read the task file (") + e.what() + ")"));
  }
  src.hash = hash_bytes(src.text);  // as replays store it
  return src;
}

const std::vector<std::string>& handler_names() {
  static const std::vector<std::string> names = {"caught",   "poured",  "spilled",   "overflowed",
                                                 "dipped",   "undipped", "inflow",   "submerged",
                                                 "drained",  "finished"};
  return names;
}

TaskScript::TaskScript(const TaskSource& source, script::SandboxOptions options, script::SceneBinding& scene)
    : file_(source.chunk_name),
      scene_(scene),
      console_(std::make_unique<script::ScriptConsole>(options.print)),
      box_(std::make_unique<script::Sandbox>(printing_to(std::move(options), *console_))) {
  lua_State* L = box_->state();
  script::open_scene_bindings(L);
  const int n = box_->run_string(source.text, file_, 1);
  // Stack: task value (n == 1).
  if (n < 1 || lua_isnil(L, -1)) {
    lua_settop(L, 0);
    throw script::ScriptError(script::Rule::task_api, file_, 0,
                              "the task file returned nothing; it must end with `return task`, a "
                              "table with title, brief, time_limit, setup and score");
  }
  if (!lua_istable(L, -1)) {
    const std::string type = luaL_typename(L, -1);
    lua_settop(L, 0);
    throw script::ScriptError(script::Rule::task_api, file_, 0,
                              "the task file returned a " + type + "; it must return a table");
  }
  task_ = script::LuaRef::pop(L);  // Stack: empty.
  script::push_scene(L, scene_);
  scene_value_ = script::LuaRef::pop(L);
  // Unknown keys first: `tiem_limit` is better told as a typo than as a missing time_limit.
  check_keys();

  // The trainee's words: a string, or a table of languages of which the scene's is shown.
  auto words = [&](const char* key, std::string& out, bool required) {
    push_field(key);
    std::string problem;
    const auto text = script::language_text(L, -1, scene_.language, problem);
    lua_pop(L, 1);
    if (!problem.empty()) api_error(nullptr, std::string("'") + key + "' in the task table " + problem);
    if (!text && required)
      api_error(nullptr, std::string("the task table needs '") + key + "', a string or a table of languages (it is missing)");
    if (text) out = *text;
  };
  words("title", title_, true);
  words("brief", brief_, true);
  // What it takes to pass, in words, for the start card and the result screen (optional).
  words("pass_rule", pass_rule_, false);
  read_set();
  read_bubble_level();
  push_field("time_limit");
  if (lua_type(L, -1) != LUA_TNUMBER || !(lua_tonumber(L, -1) > 0) || !std::isfinite(lua_tonumber(L, -1))) {
    lua_pop(L, 1);
    api_error(nullptr, "the task table needs 'time_limit', a number of seconds > 0");
  }
  time_limit_ = lua_tonumber(L, -1);
  lua_pop(L, 1);
  // A headless play or a check runs until the time limit: an hour bounds both.
  if (time_limit_ > script::kMaxTimeLimitSeconds)
    api_error(nullptr, "'time_limit' is " + std::to_string(time_limit_) + " s, over the limit of " +
                           std::to_string(static_cast<int>(script::kMaxTimeLimitSeconds)) + " s (an hour)");

  auto function_field = [&](const char* key, bool required) {
    push_field(key);
    const int type = lua_type(L, -1);
    const std::string tname = luaL_typename(L, -1);
    lua_pop(L, 1);
    if (type == LUA_TFUNCTION) return true;
    if (type == LUA_TNIL && !required) return false;
    api_error(nullptr, std::string("'") + key + "' in the task table must be a function" +
                           (type == LUA_TNIL ? " (it is missing)" : " (it is a " + tname + ")"));
  };
  function_field("setup", true);
  function_field("score", true);
  read_controls();
  has_update_ = function_field("update", false);
  has_demo_ = function_field("demo", false);
}

// An optional field of the task table: false (nothing pushed) when it is absent; its value
// pushed when it has `type`; else the task's error, naming the field, what it must be
// (`what`) and what it is.
bool TaskScript::push_optional_field(const char* key, int type, const char* what) {
  lua_State* L = box_->state();
  push_field(key);
  const int got = lua_type(L, -1);
  if (got == LUA_TNIL) {
    lua_pop(L, 1);
    return false;
  }
  if (got != type) {
    const std::string tname = luaL_typename(L, -1);
    lua_pop(L, 1);
    api_error(nullptr, std::string("'") + key + "' in the task table must be " + what + " (it is a " + tname + ")");
  }
  return true;
}

// The scene set to draw the exercise in (docs/rendering.md, "Scene sets"): drawing only,
// so it changes no result; a name that is not a set is refused rather than drawn bare.
void TaskScript::read_set() {
  lua_State* L = box_->state();
  static constexpr std::array<std::string_view, 2> kSets = {"lab", "kitchen"};
  if (!push_optional_field("set", LUA_TSTRING, "a string, \"lab\" or \"kitchen\"")) return;
  std::string name = lua_tostring(L, -1);
  lua_pop(L, 1);
  if (std::find(kSets.begin(), kSets.end(), name) == kSets.end())
    api_error(nullptr, "unknown set " + quote(name) + " in the task table" + script::did_you_mean(name, kSets) +
                           "; the sets are \"lab\" and \"kitchen\"");
  set_ = std::move(name);
}

// Whether the HUD shows the held vessel's bubble level (docs/rendering.md): only a task whose
// skill includes keeping the vessel level asks for it (catch, carry_soup); in a pour the
// trainee tilts on purpose and the dial would only nag. Drawing only, like `set`.
void TaskScript::read_bubble_level() {
  lua_State* L = box_->state();
  if (!push_optional_field("bubble_level", LUA_TBOOLEAN, "true or false")) return;
  bubble_level_ = lua_toboolean(L, -1) != 0;
  lua_pop(L, 1);
}

void TaskScript::check_keys() {
  lua_State* L = box_->state();
  // Every key must be one the runtime reads: a typo (`updat`, `dmeo`, `tiem_limit`,
  // `on_caugth`) would otherwise be a field or handler that silently never counts.
  std::vector<std::string> known_names = {"title", "brief", "time_limit", "setup", "update",
                                          "score", "demo", "pass_rule", "set", "controls",
                                          "bubble_level"};
  for (const auto& h : handler_names()) known_names.push_back("on_" + h);
  const std::vector<std::string_view> known(known_names.begin(), known_names.end());
  task_.push(L);
  lua_pushnil(L);
  std::string problem;
  int line = 0;
  while (problem.empty() && lua_next(L, -2) != 0) {  // Stack: task, key, value
    const bool is_function = lua_type(L, -1) == LUA_TFUNCTION;
    if (lua_type(L, -2) != LUA_TSTRING) {
      problem = std::string("the task table has a key that is a ") + luaL_typename(L, -2) +
                "; its keys are names (title, brief, time_limit, setup, ...)";
    } else {
      const std::string key = lua_tostring(L, -2);
      const bool handler = key.rfind("on_", 0) == 0;
      if (std::find(known.begin(), known.end(), key) == known.end()) {
        if (handler) {
          std::string list;
          for (const auto& k : handler_names()) list += (list.empty() ? "on_" : ", on_") + k;
          problem = "unknown event handler '" + key + "'" + script::did_you_mean(key, known) +
                    "; the handlers are " + list;
        } else {
          problem = "unknown key '" + key + "' in the task table" + script::did_you_mean(key, known) +
                    "; the keys are title, brief, pass_rule, time_limit, set, bubble_level, controls, setup, update, score, demo "
                    "and on_... handlers "
                    "(keep your own values in locals)";
        }
      } else if (handler && !is_function) {
        problem = "the event handler '" + key + "' must be a function (it is a " + luaL_typename(L, -1) + ")";
      } else if (handler) {
        handlers_.push_back(key.substr(3));
      }
    }
    if (!problem.empty() && is_function) {
      lua_Debug ar;
      lua_pushvalue(L, -1);
      lua_getinfo(L, ">S", &ar);  // pops the copy
      line = ar.linedefined > 0 ? ar.linedefined : 0;
    }
    lua_pop(L, 1);  // Stack: task, key
  }
  lua_settop(L, 0);
  if (!problem.empty()) throw script::ScriptError(script::Rule::task_api, file_, line, problem);
}

void TaskScript::read_controls() {
  lua_State* L = box_->state();
  push_field("controls");
  if (lua_isnil(L, -1)) {
    lua_pop(L, 1);
    return;
  }
  if (!lua_istable(L, -1)) {
    const std::string type = luaL_typename(L, -1);
    lua_pop(L, 1);
    api_error(nullptr, "'controls' in the task table must be a table {name = \"analog\" | \"button\", ...} (it is " +
                           type + ")");
  }
  std::vector<script::ControlSpec> controls;
  std::string problem;
  lua_pushnil(L);
  while (problem.empty() && lua_next(L, -2) != 0) {  // Stack: controls, name, kind
    const bool named = lua_type(L, -2) == LUA_TSTRING;
    const std::string name = named ? lua_tostring(L, -2) : std::string();
    const bool word = !name.empty() && name.size() <= 32 &&
                      std::all_of(name.begin(), name.end(), [](char c) {
                        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
                      }) && !(name[0] >= '0' && name[0] <= '9');
    const std::string kind = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : std::string();
    if (!word) {
      problem = "'controls': a control's name must be a word of lower-case letters, digits and _ (at most 32), "
                "as in controls = {valve = \"analog\"}";
    } else if (kind != "analog" && kind != "button") {
      const std::vector<std::string_view> kinds{"analog", "button"};
      problem = "'controls': control '" + name + "' must be \"analog\" (0..1) or \"button\"" +
                (kind.empty() ? std::string() : script::did_you_mean(kind, kinds));
    } else {
      controls.push_back({name, kind == "button"});
    }
    lua_pop(L, 1);  // Stack: controls, name
  }
  lua_settop(L, 0);
  if (!problem.empty()) api_error(nullptr, problem);
  // By name: a table has no order, and a replay's header and the window's bindings need one.
  std::sort(controls.begin(), controls.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  const auto buttons = std::count_if(controls.begin(), controls.end(), [](const auto& c) { return c.button; });
  const auto analog = static_cast<long>(controls.size()) - buttons;
  if (analog > script::kMaxAnalogControls || buttons > script::kMaxButtonControls)
    api_error(nullptr, "'controls': at most " + std::to_string(script::kMaxAnalogControls) + " analog controls and " +
                           std::to_string(script::kMaxButtonControls) + " buttons (the window binds no more); it declares " +
                           std::to_string(analog) + " and " + std::to_string(buttons));
  scene_.controls = std::move(controls);
  scene_.control_values.assign(scene_.controls.size(), 0.0);
}

TaskScript::~TaskScript() = default;

bool TaskScript::has_handler(const std::string& type) const {
  return std::find(handlers_.begin(), handlers_.end(), type) != handlers_.end();
}

void TaskScript::push_field(const char* name) {
  lua_State* L = box_->state();
  task_.push(L);
  lua_pushstring(L, name);
  lua_rawget(L, -2);
  lua_remove(L, -2);  // Stack: +1 (the field)
}

int TaskScript::line_of(const char* name) {
  lua_State* L = box_->state();
  push_field(name);
  int line = 0;
  if (lua_isfunction(L, -1)) {
    lua_Debug ar;
    lua_getinfo(L, ">S", &ar);  // pops the function
    line = ar.linedefined > 0 ? ar.linedefined : 0;
  } else {
    lua_pop(L, 1);
  }
  return line;
}

void TaskScript::api_error(const char* function, const std::string& message) {
  lua_settop(box_->state(), 0);
  const int line = function ? line_of(function) : 0;
  throw script::ScriptError(script::Rule::task_api, file_, line, message,
                            function ? std::string(function) + "()" : std::string());
}

void TaskScript::setup() {
  lua_State* L = box_->state();
  push_field("setup");
  scene_value_.push(L);
  box_->call(1, 0, "setup()");
}

void TaskScript::update(double dt) {
  if (!has_update_) return;
  lua_State* L = box_->state();
  push_field("update");
  scene_value_.push(L);
  lua_pushnumber(L, dt);
  box_->call(2, 0, "update()");
}

void TaskScript::event(const TaskEvent& e) {
  if (!has_handler(e.type)) return;
  lua_State* L = box_->state();
  const std::string key = "on_" + e.type;
  push_field(key.c_str());
  scene_value_.push(L);
  // The event table: type, vessel, other (also as `into` for dipping), volume (cc), time (s).
  lua_createtable(L, 0, 6);
  lua_pushstring(L, e.type.c_str());
  lua_setfield(L, -2, "type");
  if (!e.vessel.empty()) {
    lua_pushstring(L, e.vessel.c_str());
    lua_setfield(L, -2, "vessel");
  }
  if (!e.other.empty()) {
    lua_pushstring(L, e.other.c_str());
    lua_setfield(L, -2, "into");
  }
  lua_pushnumber(L, e.volume_cc);
  lua_setfield(L, -2, "volume");
  lua_pushnumber(L, e.time);
  lua_setfield(L, -2, "time");
  if (!e.reason.empty()) {
    lua_pushstring(L, e.reason.c_str());
    lua_setfield(L, -2, "reason");
  }
  // Stack: handler, scene, event
  box_->call(2, 0, key + "()");
}

TaskScore TaskScript::score() {
  lua_State* L = box_->state();
  push_field("score");
  scene_value_.push(L);
  box_->call(1, 1, "score()");
  // Stack: result
  if (!lua_istable(L, -1))
    api_error("score", std::string("score() must return a table {score = 0..100, passed = true|false, "
                                   "breakdown = {...}}; it returned a ") + luaL_typename(L, -1));
  const int res = lua_gettop(L);
  TaskScore out;
  lua_pushstring(L, "score");
  lua_rawget(L, res);
  if (lua_type(L, -1) != LUA_TNUMBER)
    api_error("score", std::string("score() returned no number 'score' (it is a ") + luaL_typename(L, -1) + ")");
  out.score = lua_tonumber(L, -1);
  lua_pop(L, 1);
  if (!(out.score >= 0 && out.score <= 100)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", out.score);
    api_error("score", std::string("score() returned a score of ") + buf + "; it must be between 0 and 100");
  }
  lua_pushstring(L, "passed");
  lua_rawget(L, res);
  if (lua_type(L, -1) != LUA_TBOOLEAN)
    api_error("score", std::string("score() returned no boolean 'passed' (it is a ") + luaL_typename(L, -1) + ")");
  out.passed = lua_toboolean(L, -1);
  lua_pop(L, 1);
  lua_pushstring(L, "breakdown");
  lua_rawget(L, res);
  if (!lua_isnil(L, -1)) {
    if (!lua_istable(L, -1)) api_error("score", "score()'s 'breakdown' must be a list of items");
    const int bd = lua_gettop(L);
    const lua_Integer n = static_cast<lua_Integer>(lua_rawlen(L, bd));
    for (lua_Integer i = 1; i <= n && i <= 1000; ++i) {
      lua_rawgeti(L, bd, i);
      const int item = lua_gettop(L);
      const std::string where = "breakdown item " + std::to_string(i);
      if (!lua_istable(L, item)) api_error("score", where + " is not a table {what = ..., value = ..., unit = ...}");
      BreakdownItem b;
      // `translated`: the trainee reads it, so it may be a table of languages too.
      auto str = [&](const char* key, std::string& dst, bool required, bool translated = false) {
        lua_pushstring(L, key);
        lua_rawget(L, item);
        std::string problem;
        if (translated && lua_istable(L, -1)) {
          const auto text = script::language_text(L, -1, scene_.language, problem);
          if (!problem.empty()) api_error("score", where + "'s '" + key + "' " + problem);
          dst = *text;
        } else if (lua_type(L, -1) == LUA_TSTRING) {
          dst = lua_tostring(L, -1);
        } else if (!lua_isnil(L, -1) || required) {
          api_error("score", where + "'s '" + key + "' must be a string" + (translated ? " or a table of languages" : ""));
        }
        lua_pop(L, 1);
      };
      auto num = [&](const char* key, std::optional<double>& dst) {
        lua_pushstring(L, key);
        lua_rawget(L, item);
        if (lua_type(L, -1) == LUA_TNUMBER) {
          const double v = lua_tonumber(L, -1);
          if (!std::isfinite(v)) api_error("score", where + "'s '" + key + "' is not finite");
          dst = v;
        } else if (!lua_isnil(L, -1)) {
          api_error("score", where + "'s '" + key + "' must be a number");
        }
        lua_pop(L, 1);
      };
      str("what", b.what, true, true);
      num("value", b.value);
      str("unit", b.unit, false);
      num("points", b.points);
      num("max", b.max);
      str("note", b.note, false, true);
      str("hint", b.hint, false, true);
      out.breakdown.push_back(std::move(b));
      lua_pop(L, 1);  // Stack: result, breakdown
    }
  }
  lua_settop(L, res - 1);  // Stack: as before the call
  return out;
}

geometry::Pose TaskScript::demo(double t, std::vector<double>* controls) {
  lua_State* L = box_->state();
  if (!has_demo_) api_error(nullptr, "the task has no demo(scene, t) to play");
  push_field("demo");
  scene_value_.push(L);
  lua_pushnumber(L, t);
  box_->call(2, 1, "demo()");
  // Stack: pose
  if (!lua_istable(L, -1))
    api_error("demo", std::string("demo() must return a pose {x =, y =, z = (cm), theta =, phi =, psi = "
                                  "(degrees)}; it returned a ") + luaL_typename(L, -1));
  const int p = lua_gettop(L);
  bool ok = true;
  std::string problem;
  geometry::Pose pose;
  pose.position.x() = pose_field(L, p, "x", true, ok, problem);
  pose.position.y() = pose_field(L, p, "y", true, ok, problem);
  pose.position.z() = pose_field(L, p, "z", true, ok, problem);
  pose.orientation.theta = pose_field(L, p, "theta", false, ok, problem) * kDegree;
  pose.orientation.phi = pose_field(L, p, "phi", false, ok, problem) * kDegree;
  pose.orientation.psi = pose_field(L, p, "psi", false, ok, problem) * kDegree;
  if (ok && controls) demo_controls(p, *controls, problem);
  ok = ok && problem.empty();
  lua_settop(L, p - 1);
  if (!ok) api_error("demo", "demo() at t = " + std::to_string(t) + " s: " + problem);
  return pose;
}

void TaskScript::demo_controls(int pose, std::vector<double>& out, std::string& problem) {
  lua_State* L = box_->state();
  out.assign(scene_.controls.size(), 0.0);
  lua_pushstring(L, "controls");
  lua_rawget(L, pose);
  if (lua_isnil(L, -1)) {
    lua_pop(L, 1);
    return;
  }
  if (!lua_istable(L, -1)) {
    problem = std::string("the pose's 'controls' must be a table {name = value} (it is a ") + luaL_typename(L, -1) + ")";
    lua_pop(L, 1);
    return;
  }
  const int table = lua_gettop(L);
  lua_pushnil(L);
  while (problem.empty() && lua_next(L, table) != 0) {  // Stack: ..., controls, name, value
    const std::string name = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : std::string("?");
    const auto it = std::find_if(scene_.controls.begin(), scene_.controls.end(),
                                 [&](const auto& c) { return c.name == name; });
    if (it == scene_.controls.end()) {
      std::vector<std::string_view> names;
      for (const auto& c : scene_.controls) names.push_back(c.name);
      problem = "the pose's 'controls' names '" + name + "', which the task does not declare" +
                script::did_you_mean(name, names);
    } else if (it->button) {
      if (lua_type(L, -1) != LUA_TBOOLEAN) problem = "the pose's control '" + name + "' is a button: true or false";
      else out[static_cast<std::size_t>(it - scene_.controls.begin())] = lua_toboolean(L, -1) ? 1.0 : 0.0;
    } else {
      const double v = lua_type(L, -1) == LUA_TNUMBER ? lua_tonumber(L, -1) : -1;
      if (!(v >= 0 && v <= 1)) problem = "the pose's control '" + name + "' is analog: a number in 0..1";
      else out[static_cast<std::size_t>(it - scene_.controls.begin())] = v;
    }
    lua_pop(L, 1);  // Stack: ..., controls, name
  }
  lua_settop(L, table - 1);
}

}  // namespace pourlab::task
