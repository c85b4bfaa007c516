// Hostile fragments combined at random (a fixed seed, so every run tries the same 300
// scripts): each script must end, as a result or as a ScriptError -- never a crash, a hang,
// or another exception. The bad-input tests check each fragment's message; this checks
// that combining them (a pattern bomb inside a pcall inside a __index, ...) changes nothing.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "script/sandbox.hpp"
#include "script_test_support.hpp"

namespace pourlab::script {
namespace {

const char* const kFragments[] = {
    "while true do end",
    "local t = {} for i = 1, 1e9 do t[i] = ('x'):rep(100) .. i end",
    "local s = ('a'):rep(30) s:find(('a*'):rep(10) .. 'b')",
    "local s = ('x'):rep(2^40)",
    "local s = (''):rep(2^50)",
    "io.write('x')",
    "os.exit(1)",
    "require('../etc/passwd')",
    "load('\\27Lua')",
    "string.dump(print)",
    "collectgarbage('stop')",
    "setmetatable({}, {__gc = print})",
    "table.move({}, 1, 2^62, 2)",
    "local function f() return f() end f()",
    "local function g() g() end g()",
    "error({})",
    "error('plain')",
    "local x = nil + 1",
    "for k, v in pairs({a = 1, b = 2, [1] = 3}) do local _ = k end",
    "math.random(1, 6)",
    "local s = ('ab'):rep(1000) s = s:gsub('a', 'c')",
    "xpcall(function() while true do end end, function() while true do end end)",
};

std::string wrap(const std::string& body, int how) {
  switch (how) {
    case 0: return body;
    case 1: return "pcall(function() " + body + " end)";
    case 2: return "xpcall(function() " + body + " end, debug_handler)";
    case 3: return "local t = setmetatable({}, {__index = function() " + body + " end}) local _ = t.x";
    case 4: return "local co = tostring(setmetatable({}, {__tostring = function() " + body +
                   " return '' end}))";
    default: return "for i = 1, 3 do " + body + " end";
  }
}

TEST(SandboxMix, EveryCombinationEndsInAResultOrAScriptError) {
  std::mt19937_64 rng(20261213);
  const int n = static_cast<int>(std::size(kFragments));
  int errors = 0;
  for (int round = 0; round < 300; ++round) {
    std::string code = "local function debug_handler(m) return m end\n";
    const int parts = 1 + static_cast<int>(rng() % 3);
    for (int p = 0; p < parts; ++p)
      code += wrap(kFragments[rng() % n], static_cast<int>(rng() % 6)) + "\n";
    SandboxOptions o = test::test_options();
    o.limits.instructions = 300'000;
    o.limits.memory_bytes = 8u << 20;
    Sandbox box(o);
    try {
      box.run_string(code, "mix", 0);
    } catch (const ScriptError&) {
      ++errors;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a ScriptError: " << e.what() << "\n" << code;
    }
  }
  EXPECT_GT(errors, 100);  // most combinations contain something that must fail
}

}  // namespace
}  // namespace pourlab::script
