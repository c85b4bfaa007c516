// The base library as task scripts see it: print and warn go to a callback; load takes
// text only; dofile and loadfile are gone; pcall/xpcall cannot swallow a broken rule;
// collectgarbage only collects and counts; setmetatable refuses finalizers; reading a
// forbidden library (io, os, ...) names the rule.
#include <array>
#include <string>
#include <string_view>

#include "script/lua_checks.hpp"
#include "script/sandbox_internal.hpp"

namespace pourlab::script {

namespace {

// Globals a task script may not have, and why each matters: io and os touch files and run
// programs, package and debug reach around the sandbox (C loaders, upvalues, hooks),
// dofile/loadfile read files, coroutine would let a script run code the budget's
// bookkeeping does not expect (and no task needs it).
constexpr std::array<std::string_view, 7> kForbidden = {"io",     "os",       "package", "debug",
                                                        "dofile", "loadfile", "coroutine"};

// __index of _G: only consulted for globals that are not there.
int missing_global(lua_State* L) {
  if (lua_type(L, 2) == LUA_TSTRING) {
    const std::string_view key = lua_tostring(L, 2);
    for (std::string_view f : kForbidden)
      if (key == f) {
        std::string msg(1, '\'');
        msg += key;
        msg += "' is not available in task scripts (sandbox)";
        Sandbox::from(L).violation(Rule::sandbox, msg);
      }
  }
  return 0;  // nil, as for any other missing global
}

int sandbox_print(lua_State* L) {
  const int n = lua_gettop(L);
  std::string line;
  for (int i = 1; i <= n; ++i) {
    std::size_t len = 0;
    const char* s = luaL_tolstring(L, i, &len);  // honours __tostring
    if (i > 1) line += '\t';
    line.append(s, len);
    lua_pop(L, 1);
  }
  return guarded(L, "print", [&] {
    Sandbox::Hooks::print(Sandbox::from(L), script_location(L, 1), line);
    return 0;
  });
}

int sandbox_warn(lua_State* L) {
  const int n = lua_gettop(L);
  luaL_checkstring(L, 1);
  std::string msg;
  for (int i = 1; i <= n; ++i) msg += luaL_checkstring(L, i);
  if (n == 1 && !msg.empty() && msg[0] == '@') return 0;  // "@on"/"@off": control messages
  return guarded(L, "warn", [&] {
    Sandbox::Hooks::print(Sandbox::from(L), script_location(L, 1), "warning: " + msg);
    return 0;
  });
}

// load(chunk [, chunkname [, mode [, env]]]) with mode forced to "t": a binary chunk is
// unchecked bytecode, which can crash the VM.
int sandbox_load(lua_State* L) {
  Sandbox& box = Sandbox::from(L);
  if (lua_type(L, 1) == LUA_TSTRING) {
    std::size_t len = 0;
    const char* s = lua_tolstring(L, 1, &len);
    if (len > 0 && s[0] == LUA_SIGNATURE[0])
      box.violation(Rule::sandbox,
                    "load: binary chunks (bytecode) are not available in task scripts (sandbox)");
  }
  if (!lua_isnoneornil(L, 3)) {
    const char* mode = luaL_checkstring(L, 3);
    if (std::string_view(mode) != "t")
      box.violation(Rule::sandbox, std::string("load: mode '") + mode +
                                       "' is not available in task scripts, only 't' (sandbox)");
  }
  const bool has_env = !lua_isnone(L, 4);
  lua_settop(L, 4);
  lua_pushliteral(L, "t");
  lua_replace(L, 3);
  if (!has_env) lua_settop(L, 3);  // absent env means "the globals", nil means nil
  return original(L)(L);
}

// pcall and xpcall as in Lua, except that a broken sandbox rule is raised again: a script
// must not be able to catch "time budget exceeded" and carry on.
int sandbox_pcall(lua_State* L) {
  luaL_checkany(L, 1);
  const int status = lua_pcall(L, lua_gettop(L) - 1, LUA_MULTRET, 0);
  if (status != LUA_OK && Sandbox::Hooks::aborting(Sandbox::from(L)))
    Sandbox::Hooks::raise_again(L);
  lua_pushboolean(L, status == LUA_OK);
  lua_insert(L, 1);
  return lua_gettop(L);
}

// The script's message handler, called through this so that it never runs for a broken
// rule: such an error is raised from the count hook, and Lua calls the message handler
// before it leaves the hook, with hooks off -- a handler that loops would never be stopped.
int script_message_handler(lua_State* L) {
  if (Sandbox::Hooks::aborting(Sandbox::from(L))) return 1;  // the error as it is
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, 1);
  return 1;
}

int sandbox_xpcall(lua_State* L) {
  const int n = lua_gettop(L);
  luaL_checktype(L, 2, LUA_TFUNCTION);  //  [f h args...]
  lua_pushvalue(L, 2);
  lua_pushcclosure(L, script_message_handler, 1);
  lua_replace(L, 2);
  lua_pushvalue(L, 1);
  lua_rotate(L, 3, 1);  //                   [f h f args...]
  const int status = lua_pcall(L, n - 2, LUA_MULTRET, 2);
  if (status != LUA_OK && Sandbox::Hooks::aborting(Sandbox::from(L)))
    Sandbox::Hooks::raise_again(L);
  lua_pushboolean(L, status == LUA_OK);
  lua_insert(L, 3);
  return lua_gettop(L) - 2;
}

// collectgarbage: "collect" (the default) and "count" only. "stop" would let a script turn
// off the collector, "generational"/"incremental"/"step"/"setpause" tune it: none matters to
// a task and all change how memory (so the cap) behaves. A full collection costs budget in
// proportion to the heap, so calling it in a loop cannot stall the process.
int sandbox_collectgarbage(lua_State* L) {
  Sandbox& box = Sandbox::from(L);
  const std::string opt = luaL_optstring(L, 1, "collect");
  if (opt == "count") {
    const int kb = lua_gc(L, LUA_GCCOUNT, 0);
    const int b = lua_gc(L, LUA_GCCOUNTB, 0);
    lua_pushnumber(L, static_cast<lua_Number>(kb) + static_cast<lua_Number>(b) / 1024.0);
    return 1;
  }
  if (opt == "collect") {
    box.charge(box.memory_in_use() / 16);
    lua_gc(L, LUA_GCCOLLECT, 0);
    lua_pushinteger(L, 0);
    return 1;
  }
  box.violation(Rule::sandbox, "collectgarbage('" + opt +
                                   "') is not available in task scripts, only 'collect' and "
                                   "'count' (sandbox)");
}

// setmetatable without __gc: a finalizer runs whenever the collector gets to it -- inside
// another call's budget, or while the sandbox closes, outside any.
int sandbox_setmetatable(lua_State* L) {
  if (lua_type(L, 2) == LUA_TTABLE) {
    lua_pushliteral(L, "__gc");
    const bool has_gc = lua_rawget(L, 2) != LUA_TNIL;
    lua_pop(L, 1);
    if (has_gc)
      Sandbox::from(L).violation(
          Rule::sandbox, "setmetatable: __gc metamethods are not available in task scripts (sandbox)");
  }
  return original(L)(L);
}

}  // namespace

void install_base(lua_State* L) {
  lua_rawgeti(L, LUA_REGISTRYINDEX, LUA_RIDX_GLOBALS);  // [_G]
  const int g = lua_gettop(L);
  for (const char* name : {"dofile", "loadfile"}) {
    lua_pushnil(L);
    lua_setfield(L, g, name);
  }
  lua_pushcfunction(L, sandbox_print);
  lua_setfield(L, g, "print");
  lua_pushcfunction(L, sandbox_warn);
  lua_setfield(L, g, "warn");
  lua_pushcfunction(L, sandbox_pcall);
  lua_setfield(L, g, "pcall");
  lua_pushcfunction(L, sandbox_xpcall);
  lua_setfield(L, g, "xpcall");
  lua_pushcfunction(L, sandbox_collectgarbage);
  lua_setfield(L, g, "collectgarbage");
  wrap_function(L, g, "load", sandbox_load);
  wrap_function(L, g, "setmetatable", sandbox_setmetatable);
  // _G's metatable: names the rule for forbidden globals; locked so a script cannot remove
  // it (getmetatable(_G) gives the string, setmetatable(_G, ...) fails).
  lock_with_index(L, g, missing_global);
  lua_pop(L, 1);
}

}  // namespace pourlab::script
