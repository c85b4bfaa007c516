// Every bad-input case of issue 4 that belongs to the sandbox: each fixture under
// data/scripts/tasks/ must end in a ScriptError with the right rule, file, line and message
// -- no crash, no hang (the ctest timeout is the backstop), no file touched.
#include <filesystem>
#include <fstream>
#include <span>
#include <string>

#include <gtest/gtest.h>

#include <lua.hpp>

#include "script/sandbox.hpp"
#include "script_test_support.hpp"

namespace pourlab::script {
namespace {

using test::task;
using test::test_options;

struct BadCase {
  const char* name;      // fixture: data/scripts/tasks/NAME.lua
  const char* callback;  // a function of the returned table to call, or "" for the file
  Rule rule;
  int line;              // 0: not checked
  const char* message;   // a part of ScriptError::message()
};

// gtest prints parameters; keep it short.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

ScriptError run_case(const BadCase& c) {
  Sandbox box(test_options());
  lua_State* L = box.state();
  try {
    box.run_file(task(c.name), 1);
    if (*c.callback != '\0') {
      EXPECT_EQ(lua_type(L, -1), LUA_TTABLE) << c.name << " should return its task table";
      lua_getfield(L, -1, c.callback);
      lua_pushnil(L);            // scene
      lua_pushnumber(L, 0.01);  // dt
      box.call(2, 0, std::string(c.callback) + "()");
    }
  } catch (const ScriptError& e) {
    return e;
  }
  ADD_FAILURE() << c.name << " ran without an error";
  return ScriptError(Rule::internal, "", 0, "no error");
}

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, EndsInTheRightScriptError) {
  const BadCase& c = GetParam();
  const ScriptError e = run_case(c);
  EXPECT_EQ(rule_name(e.rule()), std::string(rule_name(c.rule))) << e.what();
  EXPECT_EQ(e.file(), std::string("scripts/tasks/") + c.name + ".lua") << e.what();
  if (c.line > 0) {
    EXPECT_EQ(e.line(), c.line) << e.what();
  }
  EXPECT_NE(e.message().find(c.message), std::string::npos)
      << "expected '" << c.message << "' in: " << e.what();
  // what() is the one line the command line prints.
  EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  EXPECT_EQ(std::string(e.what()).rfind(e.file(), 0), 0u) << e.what();
}

const BadCase kCases[] = {
    {"syntax_error", "", Rule::syntax, 4, "'then' expected"},
    {"runtime_error", "update", Rule::runtime, 6, "attempt to index a nil value (local 'cup')"},
    {"endless_loop", "update", Rule::time_budget, 5,
     "time budget exceeded (10,000,000 instructions)"},
    {"endless_pcall", "update", Rule::time_budget, 0, "time budget exceeded"},
    {"memory_bomb", "setup", Rule::memory_cap, 6, "memory cap of 64 MB exceeded"},
    {"memory_bomb_pcall", "", Rule::memory_cap, 5, "memory cap of 64 MB exceeded"},
    {"backtracking", "", Rule::pattern_cost, 4, "string.find: pattern 'a*a*a*"},
    {"huge_rep", "", Rule::size_cap, 3,
     "string.rep: the result would be 1,000,000,000,000 bytes, over the cap of 16 MB"},
    {"empty_rep", "", Rule::time_budget, 2, "time budget exceeded"},
    {"io", "", Rule::sandbox, 3, "'io' is not available in task scripts (sandbox)"},
    {"os", "", Rule::sandbox, 2, "'os' is not available in task scripts (sandbox)"},
    {"require_path", "", Rule::sandbox, 2,
     "require: '../../../../etc/passwd' is not a module name"},
    {"require_missing", "", Rule::runtime, 2,
     "require: module 'no_such_module' not found: no file scripts/lib/no_such_module.lua"},
    {"dofile", "", Rule::sandbox, 2, "'dofile' is not available in task scripts (sandbox)"},
    {"loadfile", "", Rule::sandbox, 2, "'loadfile' is not available in task scripts (sandbox)"},
    {"load_bytecode", "", Rule::sandbox, 3, "load: binary chunks (bytecode) are not available"},
    {"load_mode_b", "", Rule::sandbox, 2, "load: mode 'b' is not available"},
    {"string_dump", "", Rule::sandbox, 2, "'string.dump' is not available in task scripts"},
    {"debug", "", Rule::sandbox, 2, "'debug' is not available in task scripts (sandbox)"},
    {"package", "", Rule::sandbox, 2, "'package' is not available in task scripts (sandbox)"},
    {"collectgarbage_stop", "", Rule::sandbox, 2, "collectgarbage('stop') is not available"},
    {"gc_metamethod", "", Rule::sandbox, 2, "__gc metamethods are not available"},
    {"binary_task", "", Rule::sandbox, 0, "precompiled (binary) chunks are not allowed"},
};

INSTANTIATE_TEST_SUITE_P(Sandbox, BadInput, ::testing::ValuesIn(kCases),
                         [](const auto& test) { return std::string(test.param.name); });

TEST(BadInput, ATaskThatReturnsNothingLeavesNilForTheLoaderToReject) {
  Sandbox box(test_options());
  EXPECT_EQ(box.run_file(task("returns_nothing"), 1), 1);
  EXPECT_TRUE(lua_isnil(box.state(), -1));
}

TEST(BadInput, TheBudgetErrorNamesTheCall) {
  const ScriptError e = run_case({"endless_loop", "update", Rule::time_budget, 5, ""});
  EXPECT_STREQ(e.what(),
               "scripts/tasks/endless_loop.lua:5: time budget exceeded (10,000,000 "
               "instructions) in update()");
  EXPECT_EQ(e.context(), "update()");
  EXPECT_NE(e.traceback().find("scripts/tasks/endless_loop.lua:5"), std::string::npos)
      << e.traceback();
}

TEST(BadInput, OsExecuteRanNothing) {
  std::filesystem::remove("/tmp/pourlab-sandbox-escaped");
  run_case({"os", "", Rule::sandbox, 2, ""});
  EXPECT_FALSE(std::filesystem::exists("/tmp/pourlab-sandbox-escaped"));
}

TEST(BadInput, AMissingTaskFileIsAFileError) {
  Sandbox box(test_options());
  try {
    box.run_file(task("no_such_task"), 1);
    FAIL() << "no error";
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.rule(), Rule::file);
    EXPECT_STREQ(e.what(), "scripts/tasks/no_such_task.lua: cannot read the file: no such file");
  }
}

TEST(BadInput, TheSandboxIsUsableAfterEachError) {
  Sandbox box(test_options());
  for (const char* name : {"endless_loop", "memory_bomb", "io", "backtracking"}) {
    try {
      box.run_file(task(name), 1);
      lua_getfield(box.state(), -1, name[0] == 'e' ? "update" : "setup");
      box.call(0, 0, "x()");
    } catch (const ScriptError&) {
    }
    lua_settop(box.state(), 0);
    EXPECT_EQ(box.run_string("local s = 0 for i = 1, 100 do s = s + i end return s", "ok", 1), 1)
        << "after " << name;
    EXPECT_EQ(lua_tointeger(box.state(), -1), 5050);
    lua_settop(box.state(), 0);
  }
}

// Each snippet, in a fresh sandbox, must end in an error breaking `rule`.
void expect_rule(std::span<const char* const> snippets, Rule rule) {
  for (const char* code : snippets) {
    Sandbox box(test_options());
    auto e = test::error_of(box, code);
    ASSERT_TRUE(e.has_value()) << code;
    EXPECT_EQ(e->rule(), rule) << code << ": " << e->what();
  }
}

// Each of these loops inside C in proportion to a number the script chooses; the
// instruction charges turn them into budget errors.
TEST(BadInput, LongCLoopsRunOutOfBudget) {
  const char* cases[] = {
      "table.move({}, 1, 2^62, 2)",
      "local t = setmetatable({}, {__len = function() return 2^53 end}) table.insert(t, 1, 1)",
      "local t = setmetatable({}, {__len = function() return 2^53 end}) table.remove(t, 1)",
      "local t = setmetatable({}, {__len = function() return 2^40 end}) table.concat(t)",
      "while true do collectgarbage() end",
      "local s = ('x'):rep(1 << 20) while true do local t = s .. 'y' end",
      // A message handler that never returns, after a broken rule (Lua would run it with
      // hooks off) and after an ordinary error (hooks on).
      "xpcall(function() while true do end end, function() while true do end end)",
      "xpcall(function() error('x') end, function() while true do end end)",
      "error(setmetatable({}, {__tostring = function() while true do end end}))",
      "local function f() return f() end return f()",
  };
  expect_rule(cases, Rule::time_budget);
}

TEST(BadInput, HugeResultsHitTheSizeCap) {
  const char* cases[] = {
      "local t = {} for i = 1, 40 do t[i] = ('x'):rep(1 << 19) end return table.concat(t)",
      "local s = ('x'):rep(10 << 20) return string.format('%s%s', s, s)",
  };
  expect_rule(cases, Rule::size_cap);
}

TEST(BadInput, DeepRecursionIsAnOrdinaryError) {
  Sandbox box(test_options());
  auto e = test::error_of(box, "local function f() return 1 + f() end return f()");
  ASSERT_TRUE(e.has_value());
  EXPECT_TRUE(e->rule() == Rule::runtime || e->rule() == Rule::memory_cap) << e->what();
  auto c = test::error_of(
      box, "local t = setmetatable({}, {__index = function(t, k) return t[k] end}) return t.x");
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->rule(), Rule::runtime) << c->what();
}

TEST(BadInput, OtherForbiddenThings) {
  const std::pair<const char*, const char*> cases[] = {
      {"return coroutine.create(print)", "'coroutine' is not available"},
      {"setmetatable(_G, nil)", "cannot change a protected metatable"},
      {"getmetatable('').__index = nil", "attempt to index a string value"},
      {"math.randomseed(42)", "the engine seeds the generator"},
      {"math.randomseed()", "needs a seed"},
      {"collectgarbage('generational')", "collectgarbage('generational') is not available"},
      {"return ('x'):dump()", "'string.dump' is not available"},
      {"return load('return 1', 'c', 'bt')", "load: mode 'bt' is not available"},
      {"pcall(function() return io end) return 1", "'io' is not available"},
  };
  for (const auto& [code, message] : cases) {
    Sandbox box(test_options());
    auto e = test::error_of(box, code);
    ASSERT_TRUE(e.has_value()) << code;
    EXPECT_NE(e->message().find(message), std::string::npos) << code << ": " << e->what();
    EXPECT_EQ(e->file(), "test") << e->what();
    EXPECT_EQ(e->line(), 1) << e->what();
  }
}

TEST(BadInput, RequireCannotFollowALinkOutOfLib) {
  const auto root = std::filesystem::temp_directory_path() / "pourlab_sandbox_link_test";
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "scripts" / "lib");
  { std::ofstream(root / "outside.lua") << "return { secret = 42 }\n"; }
  std::filesystem::create_symlink(root / "outside.lua", root / "scripts" / "lib" / "escape.lua");
  SandboxOptions o;
  o.scripts_dir = root / "scripts";
  Sandbox box(o);
  auto e = test::error_of(box, "return require('escape')");
  std::filesystem::remove_all(root);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->rule(), Rule::sandbox);
  EXPECT_NE(e->message().find("scripts/lib/escape.lua leads outside scripts/lib/"),
            std::string::npos)
      << e->what();
}

TEST(BadInput, AnErrorInAModuleNamesTheModule) {
  Sandbox box(test_options());
  auto e = test::error_of(box, "local b = require('broken')");
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->file(), "scripts/lib/broken.lua") << e->what();
  EXPECT_EQ(e->line(), 3) << e->what();
  EXPECT_NE(e->message().find("attempt to perform arithmetic on a nil value"), std::string::npos)
      << e->what();
}

}  // namespace
}  // namespace pourlab::script
