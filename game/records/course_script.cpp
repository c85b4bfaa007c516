// A course file run in the task sandbox (course_script.hpp). The file builds its course
// through two bindings, exercise{} and course{}, so that every check raises its error at the
// line that says the wrong thing (a table constructor keeps no lines of its own).
#include "records/course_script.hpp"

#include <lua.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <utility>

#include "core/errors.hpp"
#include "core/text_quote.hpp"
#include "task/data_dir.hpp"
#include "script/lua_checks.hpp"
#include "script/lua_userdata.hpp"
#include "script/sandbox.hpp"
#include "script/sandbox_path.hpp"

namespace pourlab::records {
namespace {

namespace fs = std::filesystem;

constexpr const char* kExerciseType = "CourseExercise";
constexpr const char* kCourseType = "Course";

// What the bindings build, reached through their upvalue.
struct Build {
  fs::path tasks_dir;
  Course course;
  bool made = false;  // course{} ran
};

struct CourseMade {};  // the value course{} returns; the file must return it

std::string number_shown(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

Build& build_of(lua_State* L) { return *static_cast<Build*>(lua_touserdata(L, lua_upvalueindex(1))); }

// A key of the table at `arg` must be one of `known` (a typo such as pass_mak must not leave
// a default in place); array entries are the caller's business when `allow_array`.
void check_keys(lua_State* L, const char* fn, int arg, std::initializer_list<const char*> known, bool allow_array) {
  lua_pushnil(L);
  while (lua_next(L, arg) != 0) {  // Stack: key, value
    const bool is_index = lua_type(L, -2) == LUA_TNUMBER && lua_isinteger(L, -2);
    if (!(allow_array && is_index)) {
      const std::string key =
          lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : std::string("(") + luaL_typename(L, -2) + ")";
      bool ok = false;
      for (const char* k : known) ok = ok || key == k;
      if (!ok) {
        std::string list;
        for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
        script::raise(L, fn, "unknown key '" + key + "'; the keys are: " + list +
                                 (allow_array ? ", and the exercise{...} entries" : ""));
      }
    }
    lua_pop(L, 1);  // Stack: key
  }
}

// The string field `key` of the table at `arg`, required and not blank.
std::string text_field(lua_State* L, const char* fn, int arg, const char* key) {
  lua_pushstring(L, key);
  lua_rawget(L, arg);
  if (lua_type(L, -1) != LUA_TSTRING)
    script::raise(L, fn, std::string("'") + key + "' must be a string, got " + script::type_name(L, -1));
  std::string s = lua_tostring(L, -1);
  lua_pop(L, 1);
  if (s.find_first_not_of(" \t") == std::string::npos) script::raise(L, fn, std::string("'") + key + "' is empty");
  return s;
}

// exercise { task = "catch", pass_mark = 60 }
int l_exercise(lua_State* L) {
  const char* fn = "exercise";
  if (lua_gettop(L) != 1 || lua_type(L, 1) != LUA_TTABLE)
    script::raise(L, fn, "takes one table: exercise { task = \"catch\", pass_mark = 60 }");
  check_keys(L, fn, 1, {"task", "pass_mark"}, false);
  const Build& b = build_of(L);
  CourseStep step;
  std::string name = text_field(L, fn, 1, "task");
  if (fs::path(name).extension() != ".lua") name += ".lua";
  const script::ScriptPath where = script::resolve_script_path(name, {b.tasks_dir});
  if (!where.refused.empty()) script::raise(L, fn, "task " + quote(name) + " " + where.refused);
  std::error_code ec;
  if (!where.found || !fs::is_regular_file(where.file, ec))
    script::raise(L, fn, "no task file " + quote(name) + " in " + quote(b.tasks_dir.generic_string(), 200));
  step.task_path = where.file;
  step.task_name = fs::path(name).stem().string();
  lua_pushliteral(L, "pass_mark");
  lua_rawget(L, 1);
  if (lua_type(L, -1) != LUA_TNUMBER)
    script::raise(L, fn, "'pass_mark' must be a score from 0 to 100, got " + script::type_name(L, -1));
  step.pass_mark = lua_tonumber(L, -1);
  lua_pop(L, 1);
  if (!std::isfinite(step.pass_mark) || step.pass_mark < 0 || step.pass_mark > 100)
    script::raise(L, fn, "'pass_mark' is " + number_shown(step.pass_mark) + "; it must be a score from 0 to 100");
  lua_Debug ar;
  if (lua_getstack(L, 1, &ar) && lua_getinfo(L, "l", &ar)) step.line = ar.currentline;
  script::push_new<CourseStep>(L, kExerciseType, std::move(step));
  return 1;
}

// course { title = ..., brief = ..., exercise {...}, ... }
int l_course(lua_State* L) {
  const char* fn = "course";
  Build& b = build_of(L);
  if (b.made) script::raise(L, fn, "a course file makes one course: course{...} was called before");
  if (lua_gettop(L) != 1 || lua_type(L, 1) != LUA_TTABLE)
    script::raise(L, fn, "takes one table: course { title = ..., brief = ..., exercise {...}, ... }");
  check_keys(L, fn, 1, {"title", "brief"}, true);
  Course c;
  c.title = text_field(L, fn, 1, "title");
  c.brief = text_field(L, fn, 1, "brief");
  const lua_Integer n = static_cast<lua_Integer>(lua_rawlen(L, 1));
  std::set<std::string> seen;
  for (lua_Integer i = 1; i <= n; ++i) {
    lua_rawgeti(L, 1, i);
    const auto* step = script::test_udata<CourseStep>(L, -1, kExerciseType);
    if (step == nullptr)
      script::raise(L, fn, "entry " + std::to_string(i) + " must be an exercise{...}, got " + script::type_name(L, -1));
    if (!seen.insert(step->task_name).second)
      script::raise(L, fn, "the exercise " + quote(step->task_name) + " is in the course twice (again at line " +
                               std::to_string(step->line) + ")");
    c.steps.push_back(*step);
    lua_pop(L, 1);
  }
  // Entries past a hole (or at 0, -1) would be silently dropped: the list must be 1..n.
  lua_pushnil(L);
  while (lua_next(L, 1) != 0) {
    lua_pop(L, 1);
    if (lua_type(L, -1) == LUA_TNUMBER && (!lua_isinteger(L, -1) || lua_tointeger(L, -1) < 1 || lua_tointeger(L, -1) > n))
      script::raise(L, fn, "the exercises must be a plain list (a key " + number_shown(lua_tonumber(L, -1)) +
                               " is outside 1.." + std::to_string(n) + ")");
  }
  if (c.steps.empty()) script::raise(L, fn, "the course has no exercise; list them as exercise { task = ..., pass_mark = ... }");
  b.course = std::move(c);
  b.made = true;
  script::push_new<CourseMade>(L, kCourseType);
  return 1;
}

void push_binding(script::Sandbox& box, Build& b, lua_CFunction f, const char* name) {
  lua_State* L = box.state();
  lua_pushlightuserdata(L, &b);
  lua_pushcclosure(L, f, 1);
  box.set_global(name);
}

/// The installation's scripts/ (docs/install.md): where a course named without a folder is.
fs::path default_scripts_dir() { return task::data_dir() / "scripts"; }

}  // namespace

Course load_course(const fs::path& path, const fs::path& scripts_dir) {
  fs::path dir = scripts_dir;
  if (dir.empty()) {
    std::error_code ec;
    const auto abs = fs::weakly_canonical(path, ec);
    dir = !ec && abs.parent_path().filename() == "courses" ? abs.parent_path().parent_path() : default_scripts_dir();
  }
  Build b;
  b.tasks_dir = dir / "tasks";
  script::SandboxOptions opts;
  opts.scripts_dir = dir;
  script::Sandbox box(opts);
  lua_State* L = box.state();
  script::register_type<CourseStep>(L, kExerciseType, nullptr);
  script::register_type<CourseMade>(L, kCourseType, nullptr);
  push_binding(box, b, &l_exercise, "exercise");
  push_binding(box, b, &l_course, "course");
  box.run_file(path, 1);  // the ScriptError of a broken file names it and the line
  const bool returned_course = script::test_udata<CourseMade>(L, -1, kCourseType) != nullptr;
  lua_settop(L, 0);
  if (!returned_course || !b.made) {
    // A name relative to scripts/'s parent, as the sandbox names the chunk.
    std::error_code ec;
    const auto rel = fs::weakly_canonical(path, ec).lexically_relative(fs::weakly_canonical(dir.parent_path(), ec));
    const std::string shown = !ec && !rel.empty() && *rel.begin() != ".." ? rel.generic_string() : path.generic_string();
    throw script::ScriptError(script::Rule::task_api, shown, 0,
                              "the course file must end with `return course { title = ..., brief = ..., "
                              "exercise { task = ..., pass_mark = ... }, ... }`");
  }
  b.course.file = path;
  b.course.name = path.stem().string();
  return std::move(b.course);
}

fs::path course_file(const std::string& name_or_file, const fs::path& scripts_dir) {
  std::error_code ec;
  const fs::path given(name_or_file);
  if (name_or_file.empty()) throw InputError("--course: give a course name (basics) or file");
  if (name_or_file.find('/') != std::string::npos || given.extension() == ".lua" || fs::is_regular_file(given, ec)) {
    if (!fs::is_regular_file(given, ec)) throw InputError(at("--course " + quote(name_or_file, 200), "no such course file"));
    return given;
  }
  const fs::path dir = (scripts_dir.empty() ? default_scripts_dir() : scripts_dir) / "courses";
  const fs::path file = dir / (name_or_file + ".lua");
  if (fs::is_regular_file(file, ec)) return file;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".lua") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw InputError(at("--course " + quote(name_or_file, 200),
                      "no course of that name in " + quote(dir.generic_string(), 200) +
                          (list.empty() ? std::string(" (it has none)") : " (it has: " + list + ")")));
}

}  // namespace pourlab::records
