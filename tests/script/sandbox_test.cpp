// The sandbox's good behaviour: what scripts can use, that the budget is a deterministic
// instruction count, math.random from the engine's generator, pairs in a fixed order,
// require of modules, print to a callback, calls and protect() from C++.
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <lua.hpp>

#include "core/errors.hpp"
#include "script/sandbox.hpp"
#include "script_test_support.hpp"

namespace pourlab::script {
namespace {

using test::error_of;
using test::test_options;

std::string run_to_string(Sandbox& box, const std::string& code) {
  lua_State* L = box.state();
  box.run_string(code, "test", 1);
  std::string out = lua_type(L, -1) == LUA_TSTRING || lua_type(L, -1) == LUA_TNUMBER
                        ? lua_tostring(L, -1)
                        : luaL_typename(L, -1);
  lua_settop(L, 0);
  return out;
}

TEST(Sandbox, OnlyTheSafeLibrariesAreThere) {
  Sandbox box(test_options());
  EXPECT_EQ(run_to_string(box, "return type(string) .. type(table) .. type(math) .. type(utf8)"),
            "tabletabletabletable");
  EXPECT_EQ(run_to_string(box,
                          "local n = 0 for _, k in ipairs({'io', 'os', 'package', 'debug', "
                          "'dofile', 'loadfile', 'coroutine'}) do "
                          "if rawget(_G, k) ~= nil then n = n + 1 end end "
                          "return n + (rawget(string, 'dump') and 1 or 0)"),
            "0");
  // An unknown global that is not a forbidden library is just nil.
  EXPECT_EQ(run_to_string(box, "return type(not_defined_anywhere)"), "nil");
}

TEST(Sandbox, TheUsualLibraryFunctionsStillWork) {
  Sandbox box(test_options());
  EXPECT_EQ(run_to_string(box, "return (('a b  c'):gsub('%s+', '-'))"), "a-b-c");
  EXPECT_EQ(run_to_string(box, "return select(2, ('cylinder:r=4,h=12'):match('^(%a+):(.*)$'))"),
            "r=4,h=12");
  EXPECT_EQ(run_to_string(box, "local t = {} for w in ('a,bb,c'):gmatch('[^,]+') do t[#t+1] = w end"
                               " return table.concat(t, '|')"),
            "a|bb|c");
  EXPECT_EQ(run_to_string(box, "return ('x.y'):find('.', 1, true)"), "2");
  EXPECT_EQ(run_to_string(box, "return ('ab'):rep(3, ',')"), "ab,ab,ab");
  EXPECT_EQ(run_to_string(box, "return string.format('%5.1f|%d|%s', 2.25, 7, 'x')"), "  2.2|7|x");
  EXPECT_EQ(run_to_string(box, "return table.concat({1, 2, 3}, ', ', 2)"), "2, 3");
  EXPECT_EQ(run_to_string(box, "return table.concat({})"), "");
  EXPECT_EQ(run_to_string(box, "local t = {3, 1, 2} table.sort(t) table.insert(t, 1, 0) "
                               "table.remove(t) return table.concat(table.move(t, 1, 3, 1, {}), '')"),
            "012");
  EXPECT_EQ(run_to_string(box, "return select('#', table.unpack({1, 2, 3}))"), "3");
  EXPECT_EQ(run_to_string(box, "return utf8.len('caf\\u{e9}')"), "4");
  EXPECT_EQ(run_to_string(box, "local f = load('return 1 + ...') return f(41)"), "42");
  EXPECT_EQ(run_to_string(box, "local env = {x = 5} return load('return x', 'c', 't', env)()"), "5");
  EXPECT_EQ(run_to_string(box, "local ok, e = pcall(error, 'boom', 0) return tostring(ok) .. e"),
            "falseboom");
  EXPECT_EQ(run_to_string(box, "return select(2, xpcall(function() error('x', 0) end, "
                               "function(m) return 'handled ' .. m end))"),
            "handled x");
  EXPECT_EQ(run_to_string(box, "return type(collectgarbage('count'))"), "number");
  EXPECT_EQ(run_to_string(box, "return collectgarbage()"), "0");
  EXPECT_EQ(run_to_string(box, "return getmetatable(setmetatable({}, {__index = {v = 9}})) ~= nil "
                               "and setmetatable({}, {__index = {v = 9}}).v"),
            "9");
}

TEST(Sandbox, PrintGoesToTheCallback) {
  std::vector<std::string> lines;
  SandboxOptions o = test_options();
  o.print = [&](std::string_view line) { lines.emplace_back(line); };
  Sandbox box(o);
  box.run_string("print('a', 1, nil, true)\nwarn('careful') warn('@on')", "test.lua", 0);
  ASSERT_EQ(lines.size(), 2u);
  // Prefixed with where the script called it, as errors are.
  EXPECT_EQ(lines[0], "test.lua:1: a\t1\tnil\ttrue");
  EXPECT_EQ(lines[1], "test.lua:2: warning: careful");
}

TEST(Sandbox, RandomComesFromTheEngineGenerator) {
  int draws = 0;
  std::uint64_t seeded = 0;
  SandboxOptions o = test_options();
  o.random_bits = [&] {
    ++draws;
    return std::uint64_t{0x8000000000000000ULL};  // exactly one half
  };
  o.random_seed = [&](std::uint64_t s) { seeded = s; };
  Sandbox box(o);
  EXPECT_EQ(run_to_string(box, "math.randomseed(77) return math.random()"), "0.5");
  EXPECT_EQ(seeded, 77u);
  EXPECT_EQ(draws, 1);
  // random(1, 4): lim = 3 is 2^2 - 1, so the draw is masked: 0x8000... & 3 = 0 -> 1.
  EXPECT_EQ(run_to_string(box, "return math.random(1, 4)"), "1");
}

TEST(Sandbox, AThrowingEngineGeneratorIsAScriptError) {
  SandboxOptions o = test_options();
  o.random_bits = []() -> std::uint64_t { throw InputError("no world yet"); };
  Sandbox box(o);
  auto e = error_of(box, "local x = 1\nreturn math.random()");
  ASSERT_TRUE(e.has_value());
  EXPECT_STREQ(e->what(), "test:2: math.random: no world yet");
}

TEST(Sandbox, ThePrivateGeneratorIsSeededAndInRange) {
  const char* code =
      "local t = {} for i = 1, 200 do local r = math.random(3, 9) "
      "assert(r >= 3 and r <= 9 and math.type(r) == 'integer') t[#t + 1] = r end "
      "local f = math.random() assert(f >= 0 and f < 1) "
      "return table.concat(t, ',', 1, 20)";
  SandboxOptions a = test_options();
  a.seed = 1;
  SandboxOptions b = test_options();
  b.seed = 2;
  Sandbox box1(a), box2(a), box3(b);
  const std::string r1 = run_to_string(box1, code);
  EXPECT_EQ(r1, run_to_string(box2, code));
  EXPECT_NE(r1, run_to_string(box3, code));
  auto e = error_of(box1, "return math.random(5, 1)");
  ASSERT_TRUE(e.has_value());
  EXPECT_NE(e->message().find("interval is empty"), std::string::npos) << e->what();
}

TEST(Sandbox, PairsVisitsKeysInAFixedOrder) {
  Sandbox box(test_options());
  EXPECT_EQ(run_to_string(box,
                          "local t = {zeta = 1, alpha = 2, [10] = 3, [2] = 4, [1.5] = 5, mid = 6, "
                          "[true] = 7, [false] = 8} "
                          "local out = {} for k, v in pairs(t) do out[#out + 1] = tostring(k) end "
                          "return table.concat(out, ' ')"),
            "1.5 2 10 alpha mid zeta false true");
  // Fields cleared during the traversal are skipped, as in Lua.
  EXPECT_EQ(run_to_string(box,
                          "local t = {a = 1, b = 2, c = 3} local out = {} "
                          "for k in pairs(t) do out[#out + 1] = k t.b = nil end "
                          "return table.concat(out)"),
            "ac");
  EXPECT_EQ(run_to_string(box,
                          "local t = setmetatable({}, {__pairs = function(t) "
                          "return function(_, k) if not k then return 1, 'one' end end, t, nil end}) "
                          "for k, v in pairs(t) do return v end"),
            "one");
}

TEST(Sandbox, TheBudgetIsAnInstructionCountThatIsTheSameEveryRun) {
  const std::string code = "local s = 0 for i = 1, 100000 do s = s + i % 7 end return s";
  std::uint64_t used[2] = {};
  for (auto& u : used) {
    Sandbox box(test_options());
    run_to_string(box, code);
    u = box.instructions_used();
  }
  EXPECT_GT(used[0], 100000u);
  EXPECT_EQ(used[0], used[1]);
}

TEST(Sandbox, EachCallGetsAFreshBudget) {
  SandboxOptions o = test_options();
  o.limits.instructions = 500'000;
  Sandbox box(o);
  lua_State* L = box.state();
  // About 200,000 instructions per call (an add and a loop step per iteration): three calls
  // in a row fit only with a fresh budget.
  box.run_string("function work() local s = 0 for i = 1, 100000 do s = s + i end return s end",
                 "test", 0);
  for (int i = 0; i < 3; ++i) {
    lua_getglobal(L, "work");
    EXPECT_EQ(box.call(0, 1, "work()"), 1);
    lua_settop(L, 0);
  }
  lua_getglobal(L, "work");
  try {
    box.call(0, 1, "work()", 10'000);
    FAIL() << "a budget of 10,000 instructions should not be enough";
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.rule(), Rule::time_budget);
    EXPECT_NE(std::string(e.what()).find("time budget exceeded (10,000 instructions) in work()"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(lua_gettop(L), 0) << "the function and arguments are popped on error";
}

// Lua cuts names in its messages to 59 characters; a task deep in a folder must still be
// named whole, at load time (syntax) and at run time (an error in a callback).
TEST(Sandbox, LongChunkNamesAreNamedWhole) {
  const std::string name = "/home/instructor/shared/exercises/2026/autumn/week-07/pouring/broken_task.lua";
  ASSERT_GT(name.size(), 59u);
  Sandbox box(test_options());
  auto syntax = error_of(box, "local x = = 1", name);
  ASSERT_TRUE(syntax.has_value());
  EXPECT_EQ(syntax->file(), name);
  EXPECT_EQ(syntax->line(), 1);
  Sandbox box2(test_options());
  box2.run_string("function f()\n  local t = nil\n  return t.x\nend", name, 0);
  lua_getglobal(box2.state(), "f");
  try {
    box2.call(0, 0, "f()");
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.file(), name);
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find(name + ":3:"), std::string::npos) << e.what();
  }
}

TEST(Sandbox, ChunkNamesAreRelativeToTheScriptsFolder) {
  Sandbox box(test_options());
  try {
    box.run_file(test::task("runtime_error"), 1);
    lua_getfield(box.state(), -1, "update");
    box.call(0, 0, "update()");
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.file(), "scripts/tasks/runtime_error.lua");
    EXPECT_EQ(e.line(), 6);
    EXPECT_NE(e.traceback().find("scripts/tasks/runtime_error.lua:6: in "), std::string::npos)
        << e.traceback();
  }
  SandboxOptions slash = test_options();
  slash.scripts_dir = slash.scripts_dir.string() + "/";
  Sandbox box2(slash);
  auto e = error_of(box2, "require('broken')");
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->file(), "scripts/lib/broken.lua") << "a trailing slash changes nothing";
  try {
    box2.run_file(test::task("runtime_error"), 1);
    lua_getfield(box2.state(), -1, "update");
    box2.call(0, 0, "update()");
    FAIL();
  } catch (const ScriptError& thrown) {
    EXPECT_EQ(thrown.file(), "scripts/tasks/runtime_error.lua");
  }
  try {
    box.run_file(test::task("runtime_error"), 1, "custom/name.lua");
    lua_getfield(box.state(), -1, "update");
    box.call(0, 0, "update()");
    FAIL();
  } catch (const ScriptError& thrown) {
    EXPECT_EQ(thrown.file(), "custom/name.lua");
  }
}

TEST(Sandbox, RequireLoadsModulesFromLibOnce) {
  Sandbox box(test_options());
  lua_State* L = box.state();
  box.run_file(test::task("require_ok"), 1);
  ASSERT_EQ(lua_type(L, -1), LUA_TTABLE);
  lua_getfield(L, -1, "same");
  EXPECT_TRUE(lua_toboolean(L, -1));
  lua_getfield(L, -2, "loads");
  EXPECT_EQ(lua_tointeger(L, -1), 1);
  lua_getfield(L, -3, "twice");
  EXPECT_EQ(lua_tointeger(L, -1), 42);
  lua_getfield(L, -4, "shape");
  EXPECT_STREQ(lua_tostring(L, -1), "cylinder:r=4,h=12");
}

TEST(Sandbox, ErrorValuesThatAreNotStrings) {
  Sandbox box(test_options());
  auto e = error_of(box, "\nerror({code = 1})");
  ASSERT_TRUE(e.has_value());
  EXPECT_STREQ(e->what(), "test:2: (error object is a table value)");
  e = error_of(box, "error(setmetatable({}, {__tostring = function() return 'custom' end}))");
  ASSERT_TRUE(e.has_value());
  EXPECT_STREQ(e->what(), "test:1: custom");
  e = error_of(box, "error('no position', 0)");
  ASSERT_TRUE(e.has_value());
  EXPECT_STREQ(e->what(), "test:1: no position");
}

TEST(Sandbox, ProtectRunsCppCodeThatTouchesScriptValues) {
  Sandbox box(test_options());
  lua_State* L = box.state();
  box.run_string("return setmetatable({}, {__index = function(t, k) return k .. '!' end})", "test", 1);
  std::string got;
  lua_pushvalue(L, 1);
  box.protect([&](lua_State* s) {
    lua_getfield(s, 1, "hi");  // runs the metamethod: only safe in a protected call
    got = lua_tostring(s, -1);
  }, "read", 1);
  EXPECT_EQ(got, "hi!");
  EXPECT_EQ(lua_gettop(L), 1) << "the argument was moved into the call";
  EXPECT_THROW(box.protect([](lua_State*) { throw InputError("engine said no"); }, "read"),
               InputError);
  try {
    lua_pushvalue(L, 1);
    box.protect([](lua_State* s) { lua_getfield(s, 1, "x"); lua_call(s, 0, 0); }, "read()", 1);
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.rule(), Rule::runtime);
    EXPECT_NE(std::string(e.what()).find("attempt to call a string value"), std::string::npos)
        << e.what();
    EXPECT_EQ(e.context(), "read()");
  }
  EXPECT_EQ(lua_gettop(L), 1);
}

TEST(Sandbox, MemoryIsCounted) {
  Sandbox box(test_options());
  const std::size_t before = box.memory_in_use();
  box.run_string("big = ('x'):rep(1 << 20)", "test", 0);
  EXPECT_GE(box.memory_in_use(), before + (1u << 20));
  box.run_string("big = nil collectgarbage()", "test", 0);
  EXPECT_LT(box.memory_in_use(), before + (1u << 19));
  EXPECT_GE(box.memory_peak(), before + (1u << 20));
}

TEST(Sandbox, ASmallerMemoryCapIsHonoured) {
  SandboxOptions o = test_options();
  o.limits.memory_bytes = 4u << 20;
  Sandbox box(o);
  auto e = error_of(box, "local t = {} for i = 1, 1e9 do t[i] = i end");
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->rule(), Rule::memory_cap);
  EXPECT_STREQ(e->what(), "test:1: memory cap of 4 MB exceeded");
  EXPECT_LE(box.memory_peak(), (4u << 20) + (1u << 20));
}

// A binding that calls back into the script (events from inside the engine step) uses
// call() too; the nested call shares the outer call's budget instead of resetting it.
int l_call_back(lua_State* L) {
  Sandbox& box = Sandbox::from(L);
  lua_pushvalue(L, 1);
  box.call(0, 0, "callback()");
  return 0;
}

TEST(Sandbox, NestedCallsShareTheOuterBudget) {
  SandboxOptions o = test_options();
  o.limits.instructions = 1'000'000;
  Sandbox box(o);
  lua_pushcfunction(box.state(), l_call_back);
  box.set_global("call_back");
  // Each callback costs about 200,000 instructions: two fit in one budget, six do not.
  const char* code =
      "local function work() local s = 0 for i = 1, 100000 do s = s + i end end "
      "for i = 1, %d do call_back(work) end";
  char buf[256];
  std::snprintf(buf, sizeof buf, code, 2);
  EXPECT_FALSE(error_of(box, buf).has_value());
  std::snprintf(buf, sizeof buf, code, 6);
  auto e = error_of(box, buf);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->rule(), Rule::time_budget) << e->what();
}

TEST(Sandbox, TheWallClockNetStopsWhatTheCountMisses) {
  SandboxOptions o = test_options();
  o.limits.instructions = std::uint64_t{1} << 62;  // a budget that never runs out
  o.limits.wall_clock = std::chrono::milliseconds(50);
  Sandbox box(o);
  auto e = error_of(box, "while true do end");
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->rule(), Rule::wall_clock);
  EXPECT_STREQ(e->what(),
               "test:1: wall-clock safety net of 50 ms exceeded before the instruction budget ran out");
}

TEST(Sandbox, AnUnprotectedErrorThrowsInsteadOfAborting) {
  Sandbox box(test_options());
  lua_State* L = box.state();
  box.run_string("return setmetatable({}, {__index = function() error('boom') end})", "test", 1);
  // Wrong on purpose: a metamethod run outside call()/protect(). It must not abort.
  try {
    lua_getfield(L, -1, "x");
    FAIL() << "no error";
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.rule(), Rule::internal);
    EXPECT_NE(std::string(e.what()).find("outside a protected call"), std::string::npos) << e.what();
  }
}

// A binding that forgets guarded(): its C++ exception is caught by Lua's own catch (Lua is
// C++ here) and the call ends as an internal error -- a bug report, not a crash.
int l_unguarded(lua_State*) { throw std::runtime_error("engine failure"); }

TEST(Sandbox, AnUnguardedBindingIsAnInternalErrorNotACrash) {
  Sandbox box(test_options());
  lua_pushcfunction(box.state(), l_unguarded);
  box.set_global("unguarded");
  auto e = error_of(box, "local x = 1\nunguarded()");
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->rule(), Rule::internal) << e->what();
  EXPECT_NE(e->message().find("guarded()"), std::string::npos) << e->what();
  EXPECT_EQ(box.run_string("return 1 + 1", "ok", 1), 1) << "the state is still usable";
}

}  // namespace
}  // namespace pourlab::script
