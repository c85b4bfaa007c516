// The string library as task scripts see it: no string.dump (it makes bytecode, which only
// load of binary chunks could use, and exposes function internals); string.rep and
// string.format under the size cap; the pattern functions refused when their worst case is
// over the pattern cap (pattern_cost.hpp), because their backtracking runs inside C where
// the count hook never fires. The wrappers call the original C functions in their own
// frame, so Lua's messages ("bad argument #2 to 'rep'") and positions stay as usual.
#include <cmath>
#include <string>

#include "script/pattern_cost.hpp"
#include "script/sandbox_internal.hpp"

namespace pourlab::script {

namespace {

std::string short_text(std::string_view s) {
  // For messages: a pattern is shown, but a long one is cut.
  if (s.size() <= 40) return std::string(s);
  return std::string(s.substr(0, 37)) + "...";
}

std::string steps_text(double steps) {
  if (!std::isfinite(steps) || steps >= 1e18) return "more than 10^18";
  return with_commas(static_cast<std::uint64_t>(steps));
}

// The patterns of find/match/gmatch/gsub: subject at 1, pattern at 2, init at 3 (find,
// match, gmatch) and plain at 4 (find).
void check_pattern(lua_State* L, const char* fn, bool has_init, bool anchor_allowed,
                   bool can_be_plain) {
  Sandbox& box = Sandbox::from(L);
  std::size_t ls = 0;
  std::size_t lp = 0;
  luaL_checklstring(L, 1, &ls);
  const char* p = luaL_checklstring(L, 2, &lp);
  std::size_t n = ls;
  if (has_init && lua_type(L, 3) == LUA_TNUMBER) {
    // Lua's init: negative counts from the end; the matcher sees the subject from there.
    const lua_Integer init = lua_tointeger(L, 3);
    const lua_Integer len = static_cast<lua_Integer>(ls);
    lua_Integer start = init > 0 ? init : (init == 0 ? 1 : (init < -len ? 1 : len + init + 1));
    n = start > len ? 0 : static_cast<std::size_t>(len - start + 1);
  }
  const bool plain = can_be_plain && lua_toboolean(L, 4) != 0;
  const PatternCost cost = pattern_cost(std::string_view(p, lp), n, anchor_allowed, plain);
  const double cap = box.limits().pattern_steps;
  if (!(cost.steps <= cap))
    box.violation(Rule::pattern_cost,
                  std::string(fn) + ": pattern '" + short_text(std::string_view(p, lp)) +
                      "' on a " + std::to_string(n) + "-byte subject may take " +
                      steps_text(cost.steps) + " steps, over the cap of " +
                      steps_text(cap) +
                      " (fewer '*', '+', '-' or '?' items, or a shorter subject) (sandbox)");
  // A matcher step is much cheaper than a VM instruction and the worst case is rarely met:
  // a sixteenth of the bound is charged.
  box.charge(static_cast<std::uint64_t>(cost.steps / 16));
}

int guarded_find(lua_State* L) {
  check_pattern(L, "string.find", true, true, true);
  return original(L)(L);
}
int guarded_match(lua_State* L) {
  check_pattern(L, "string.match", true, true, false);
  return original(L)(L);
}
int guarded_gmatch(lua_State* L) {
  check_pattern(L, "string.gmatch", true, false, false);
  return original(L)(L);
}
int guarded_gsub(lua_State* L) {
  check_pattern(L, "string.gsub", false, true, false);
  return original(L)(L);
}

// string.rep(s, n [, sep]): the result is n*|s| + (n-1)*|sep| bytes (under the size cap;
// its bytes are charged by the allocator), and even an empty result loops n times in C, so
// the repetitions are charged as well, at a sixteenth of an instruction each (one memcpy).
int guarded_rep(lua_State* L) {
  Sandbox& box = Sandbox::from(L);
  std::size_t l = 0;
  std::size_t lsep = 0;
  luaL_checklstring(L, 1, &l);
  const lua_Integer n = luaL_checkinteger(L, 2);
  luaL_optlstring(L, 3, "", &lsep);
  if (n > 0) {
    const long double total = static_cast<long double>(n) * static_cast<long double>(l) +
                              static_cast<long double>(n - 1) * static_cast<long double>(lsep);
    if (total > static_cast<long double>(box.limits().string_bytes))
      box.violation(Rule::size_cap,
                    "string.rep: the result would be " +
                        with_commas(static_cast<std::uint64_t>(std::min<long double>(total, 1e19L))) +
                        " bytes, over the cap of " + byte_text(box.limits().string_bytes));
    box.charge(static_cast<std::uint64_t>(n) / 16);
  }
  return original(L)(L);
}

// string.format: the work is linear in the result, which the memory cap already bounds; the
// size cap keeps results the same size as the other string functions may make.
int guarded_format(lua_State* L) {
  Sandbox& box = Sandbox::from(L);
  const int nres = original(L)(L);
  std::size_t len = 0;
  lua_tolstring(L, -1, &len);
  if (len > box.limits().string_bytes)
    box.violation(Rule::size_cap, "string.format: the result is " + with_commas(len) +
                                      " bytes, over the cap of " +
                                      byte_text(box.limits().string_bytes));
  return nres;
}

// __index of the string table: reached only for names that are not there.
int missing_string_function(lua_State* L) {
  if (lua_type(L, 2) == LUA_TSTRING && std::string_view(lua_tostring(L, 2)) == "dump")
    Sandbox::from(L).violation(Rule::sandbox,
                               "'string.dump' is not available in task scripts (sandbox)");
  return 0;
}

}  // namespace

void install_string(lua_State* L) {
  lua_getglobal(L, LUA_STRLIBNAME);  // [string]
  const int s = lua_gettop(L);
  lua_pushnil(L);
  lua_setfield(L, s, "dump");
  wrap_function(L, s, "find", guarded_find);
  wrap_function(L, s, "match", guarded_match);
  wrap_function(L, s, "gmatch", guarded_gmatch);
  wrap_function(L, s, "gsub", guarded_gsub);
  wrap_function(L, s, "rep", guarded_rep);
  wrap_function(L, s, "format", guarded_format);
  lock_with_index(L, s, missing_string_function);
  // The strings' own metatable ({__index = string}) is locked too, so that
  // getmetatable("").__index cannot be swapped for something else.
  lua_pushliteral(L, "");
  lua_getmetatable(L, -1);  // [string "" mt]
  lua_pushliteral(L, "string");
  lua_setfield(L, -2, "__metatable");
  lua_pop(L, 3);
}

}  // namespace pourlab::script
