// Wrong arguments to every function of the task API: each error names the function and the
// argument (or the field), at the script's line, and never reaches the engine.
#include <gtest/gtest.h>

#include "task_test_support.hpp"

namespace pourlab::task {
namespace {

struct BadCall {
  const char* call;      // Lua statement; `cup` (held vessel), `tap` and `scene` exist
  const char* expected;  // a part of the message
  bool in_setup;         // setup-only functions are called in setup, the rest in update
};

std::string source_for(const BadCall& c) {
  std::string s =
      "local task = { title = 't', brief = 'b', time_limit = 1 }\n"                                    // 1
      "function task.setup(scene)\n"                                                                    // 2
      "  local cup = scene:add_vessel { name = 'cup', shape = 'cylinder:r=4,h=10', held = true }\n"    // 3
      "  local tap = scene:add_tap { name = 'tap' }\n";                                                 // 4
  s += c.in_setup ? std::string("  ") + c.call + "\n" : std::string("\n");                              // 5
  s += "end\n"                                                                                          // 6
       "function task.update(scene, dt)\n"                                                              // 7
       "  local cup, tap = scene:vessel('cup'), scene:tap('tap')\n";                                    // 8
  s += c.in_setup ? std::string("\n") : std::string("  ") + c.call + "\n";                              // 9
  s += "end\n"
       "function task.score(scene) return { score = 0, passed = false } end\n"
       "return task\n";
  return s;
}

class Binding : public ::testing::TestWithParam<BadCall> {};

TEST_P(Binding, WrongArgumentIsNamed) {
  const BadCall& c = GetParam();
  const auto e = testing::error_of("bad_call", source_for(c), 0.05);
  ASSERT_TRUE(e.has_value()) << c.call << ": no error";
  EXPECT_NE(e->find(c.in_setup ? "bad_call.lua:5:" : "bad_call.lua:9:"), std::string::npos) << *e;
  EXPECT_NE(e->find(c.expected), std::string::npos) << c.call << " -> " << *e;
}

const BadCall kBadCalls[] = {
    // scene, in setup
    {"scene:settings(5)", "scene:settings: argument 2 'settings'", true},
    {"scene.settings(1, {})", "scene:settings: argument 1 'self'", true},
    {"scene:settings { gravity = 'down' }", "field 'gravity'", true},
    {"scene:settings { gravty = 981 }", "unknown field 'gravty'", true},
    {"scene:settings { gravity = 500 }", "scene:settings: must come before the first add_vessel", true},
    {"scene:add_place('table')", "scene:add_place: argument 2 'place'", true},
    {"scene:add_place { position = { 0, 0, 0 } }", "field 'name'", true},
    {"scene:add_place { name = '', position = { 0, 0, 0 } }", "field 'name' must not be empty", true},
    {"scene:add_place { name = 't' }", "field 'position' is missing", true},
    {"scene:add_place { name = 't', position = { 0, 0 } }", "'position' must hold 3 numbers", true},
    {"scene:add_place { name = 't', position = { 1e9, 0, 0 } }", "field 'position' must lie within", true},
    {"scene:add_place { name = 't', position = { 0, 0, 0 }, radius = 0 }", "field 'radius' must be between", true},
    {"scene:add_place { name = 't', position = { 0, 0, 0 }, radius = 0/0 }", "field 'radius' of argument 2 must be a finite number", true},
    {"scene:add_place { name = 't', position = { 0, 0, 0 }, label = 5 }", "field 'label' must be a string", true},
    {"scene:add_place { name = 't', position = { 0, 0, 0 }, lable = 'x' }", "unknown field 'lable'", true},
    // A name echoed as it was broke the message's one line at its newline.
    {"scene:add_place { name = 'a\\nb', position = { 0, 0, 0 } } scene:add_place { name = 'a\\nb', position = { 0, 0, 0 } }",
     "a place named 'a\\nb' exists already", true},
    {"scene:add_vessel { name = 'c\\r', shape = 'cylinder:r=4,h=10' } scene:add_vessel { name = 'c\\r', shape = 'cylinder:r=4,h=10' }",
     "a vessel named 'c\\r' exists already", true},
    {"scene:add_place { name = 't', position = { 0, 0, 0 } } scene:add_place { name = 't', position = { 1, 0, 0 } }",
     "a place named 't' exists already", true},
    {"scene:add_place { name = 't', position = { 0, 0, 0 } }", "scene:add_place: only in setup", false},
    {"scene:add_kind('acid')", "scene:add_kind: argument 2 'kind'", true},
    {"scene:add_kind { name = 'acid', colour = 'red' }", "scene:add_kind", true},
    {"scene:add_kind { name = 'acid', viscosity = 0 }", "field 'viscosity' must be in (0, 1e9]", true},
    {"scene:add_kind { name = 'acid', density = 'heavy' }", "field 'density'", true},
    {"scene:add_kind { name = 'acid', viscosty = 3 }", "unknown field 'viscosty'", true},
    {"scene:add_vessel(42)", "scene:add_vessel: argument 2 'vessel'", true},
    {"scene:add_vessel { name = 7, shape = 'cylinder:r=4,h=10' }", "field 'name'", true},
    {"scene:add_vessel { name = 'b', shape = 'cyl:r=4,h=10' }", "field 'shape'", true},
    {"scene:add_vessel { name = 'b', shape = 'cylinder:r=-4,h=10' }", "field 'shape'", true},
    {"scene:add_vessel { name = 'b', shape = '../secret.obj' }", "field 'shape'", true},
    {"scene:add_vessel { name = 'b', shape = 'cylinder:r=4,h=10', position = 'here' }", "position", true},
    {"scene:add_vessel { name = 'b', shape = 'cylinder:r=4,h=10', position = { 1, 2 } }", "position", true},
    {"scene:add_vessel { name = 'b', shape = 'cylinder:r=4,h=10', theta = 'x' }", "field 'theta'", true},
    {"scene:add_vessel { name = 'b', shape = 'cylinder:r=4,h=10', held = 1 }", "field 'held'", true},
    {"scene:add_vessel { name = 'b', shape = 'cylinder:r=4,h=10', held = true }", "only one vessel can be held", true},
    {"scene:add_vessel { name = 'b', shape = 'cylinder:r=4,h=10', contents = 5 }", "contents", true},
    {"scene:add_vessel { name = 'b', shape = 'cylinder:r=4,h=10', contents = { water = 'lots' } }", "contents", true},
    {"scene:add_vessel { name = 'b', shape = 'cylinder:r=4,h=10', contents = { water = 9000 } }", "does not fit", true},
    {"scene:add_vessel { name = 'b', shape = 'cylinder:r=4,h=10', pour_model = 'fast' }",
     "invalid pour model 'fast', expected one of: instant, weir", true},
    {"scene:add_vessel { name = 'cup', shape = 'cylinder:r=4,h=10' }", "exists already", true},
    {"scene:add_vessel { name = 'b', shape = 'cylinder:r=4,h=10', postion = { 0, 0, 0 } }", "unknown field 'postion'",
     true},
    {"scene:add_tap(1)", "scene:add_tap: argument 2 'tap'", true},
    {"scene:add_tap { name = 't2', rate = 'fast' }", "field 'rate'", true},
    {"scene:add_tap { name = 't2', speed = -1 }", "field 'speed'", true},
    {"scene:add_tap { name = 't2', direction = { 0, 0, 0 } }", "field 'direction'", true},
    {"scene:add_tap { name = 't2', kind = 3 }", "field 'kind'", true},
    {"scene:add_tap { name = 't2', schedule = { { 3, 1 } } }", "schedule", true},
    {"scene:add_tap { name = 't2', schedule = 'always' }", "schedule", true},
    {"scene:hold(1)", "scene:hold: argument 2 'vessel'", true},
    {"scene:finish()", "scene:finish: not in setup", true},
    // scene, at any time
    {"scene:vessel(1)", "scene:vessel: argument 2 'name'", false},
    {"scene:vessel('nope')", "no vessel named 'nope'; the vessels are: cup", false},
    {"scene:tap({})", "scene:tap: argument 2 'name'", false},
    {"scene:tap('nope')", "no tap named 'nope'", false},
    {"scene.held(1)", "scene:held: argument 1 'self'", false},
    {"scene.time(1)", "scene:time: argument 1 'self'", false},
    {"scene:ledger(1)", "scene:ledger: argument 2 'kind'", false},
    {"scene:ledger('juice')", "no liquid kind 'juice'", false},
    {"scene:hud({})", "scene:hud: argument 2 'line'", false},
    {"scene:message()", "scene:message: argument 2 'text'", false},
    {"scene:finish(1)", "scene:finish: argument 2 'reason'", false},
    {"scene:settings {}", "scene:settings: only in setup", false},
    {"scene:add_vessel { name = 'b', shape = 'cylinder:r=4,h=10' }", "scene:add_vessel: only in setup", false},
    // vessel
    {"cup.name(1)", "vessel:name: argument 1 'self'", false},
    {"cup.volume(tap)", "vessel:volume: argument 1 'self'", false},
    {"cup:volume(1)", "vessel:volume: argument 2 'kind'", false},
    {"cup:volume('juice')", "no liquid kind 'juice'", false},
    {"cup.kinds(1)", "vessel:kinds: argument 1 'self'", false},
    {"cup.level(1)", "vessel:level: argument 1 'self'", false},
    {"cup.depth(1)", "vessel:depth: argument 1 'self'", false},
    {"cup.capacity(1)", "vessel:capacity: argument 1 'self'", false},
    {"cup.tilt(1)", "vessel:tilt: argument 1 'self'", false},
    {"cup.orientation(1)", "vessel:orientation: argument 1 'self'", false},
    {"cup.position(1)", "vessel:position: argument 1 'self'", false},
    {"cup.velocity(1)", "vessel:velocity: argument 1 'self'", false},
    {"cup.pour_point(1)", "vessel:pour_point: argument 1 'self'", false},
    {"cup.caught(1)", "vessel:caught: argument 1 'self'", false},
    {"cup.poured(1)", "vessel:poured: argument 1 'self'", false},
    {"cup.is_held(1)", "vessel:is_held: argument 1 'self'", false},
    {"cup.is_dipped(1)", "vessel:is_dipped: argument 1 'self'", false},
    {"cup:add_mark('half')", "vessel:add_mark: argument 2 'volume'", false},
    {"cup:add_mark(1e6)", "vessel:add_mark: argument 2 'volume'", false},
    {"cup:add_mark(100, 5)", "vessel:add_mark: argument 3 'label'", false},
    // tap
    {"tap.name(cup)", "tap:name: argument 1 'self'", false},
    {"tap.turn_on(1)", "tap:turn_on: argument 1 'self'", false},
    {"tap.turn_off(1)", "tap:turn_off: argument 1 'self'", false},
    {"tap.is_on(1)", "tap:is_on: argument 1 'self'", false},
    {"tap.rate(1)", "tap:rate: argument 1 'self'", false},
    {"tap:set_rate('fast')", "tap:set_rate: argument 2 'rate'", false},
    {"tap:set_rate(-5)", "tap:set_rate: argument 2 'rate'", false},
};

INSTANTIATE_TEST_SUITE_P(EveryFunction, Binding, ::testing::ValuesIn(kBadCalls));

TEST(Binding, GoodCallsWork) {
  // The same functions used right: no error, and the values make sense.
  const auto e = testing::error_of("good_calls", R"(
local task = { title = 't', brief = 'b', time_limit = 1 }
function task.setup(scene)
  scene:settings { gravity = 981, particles_per_cc = 10, kill_height = -50, floor = -10 }
  scene:add_kind { name = 'acid', colour = { 1, 0, 0 } }
  local cup = scene:add_vessel { name = 'cup', shape = 'cylinder:r=4,h=10', held = true,
                                 contents = { water = 100, acid = 20 }, pour_model = 'weir' }
  cup:add_mark(100, '100 cc')
  scene:add_place { name = 'table', position = { 30, -10, 0 }, radius = 8, label = { en = 'table', ja = 'テーブル' } }
  scene:add_place { name = 'stove', position = { -30, -10, 0 } }
  scene:add_tap { name = 'tap', schedule = { { 0, 0.5 } }, kind = 'acid' }
end
function task.update(scene, dt)
  local cup, tap = scene:vessel('cup'), scene:tap('tap')
  assert(math.abs(cup:volume() - 120) < 1e-6 or cup:volume() > 120)
  assert(math.abs(cup:volume('water') - 100) < 1e-6)
  assert(cup:kinds().acid >= 20 - 1e-6)
  assert(cup:is_held() and not cup:is_dipped() and scene:held() == cup)
  assert(cup:tilt() == 0 and cup:capacity() > 500 and cup:level() < 0 and cup:depth() > 0)
  local x, y, z = cup:position()
  assert(x == 0 and y == 0 and z == 0)
  assert(tap:name() == 'tap' and tap:rate() == 10)
  local l = scene:ledger()
  assert(math.abs(l.initial - 120) < 1e-6 and l.error == 0 and math.abs(scene:ledger('acid').initial - 20) < 1e-6)
  scene:hud('one', 'two')
  scene:message('hello')
end
function task.score(scene) return { score = 0, passed = false } end
return task
)",
                                   0.2);
  EXPECT_FALSE(e.has_value()) << *e;
}

}  // namespace
}  // namespace pourlab::task
