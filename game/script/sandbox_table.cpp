// The table library as task scripts see it: the functions whose loops run inside C in
// proportion to a length the script controls -- #t can be any integer through __len --
// charge that length to the budget before they start, so `table.move({}, 1, 2^62, 2)` is a
// time-budget error instead of a hang. table.concat is rewritten to stop at the size cap.
#include <cmath>
#include <string>

#include "script/sandbox_internal.hpp"

namespace pourlab::script {

namespace {

std::uint64_t span(lua_Integer first, lua_Integer last) {
  if (last < first) return 0;
  return static_cast<std::uint64_t>(last) - static_cast<std::uint64_t>(first) + 1;
}

// insert/remove shift the elements above the position: up to #t moves.
int guarded_insert(lua_State* L) {
  Sandbox::from(L).charge(static_cast<std::uint64_t>(std::max<lua_Integer>(0, luaL_len(L, 1))));
  return original(L)(L);
}
int guarded_remove(lua_State* L) {
  Sandbox::from(L).charge(static_cast<std::uint64_t>(std::max<lua_Integer>(0, luaL_len(L, 1))));
  return original(L)(L);
}

// table.move(a1, f, e, t [, a2]): e - f + 1 moves.
int guarded_move(lua_State* L) {
  const lua_Integer f = luaL_checkinteger(L, 2);
  const lua_Integer e = luaL_checkinteger(L, 3);
  Sandbox::from(L).charge(span(f, e));
  return original(L)(L);
}

// table.sort: about n log2 n comparisons.
int guarded_sort(lua_State* L) {
  const lua_Integer n = luaL_len(L, 1);
  if (n > 1) {
    const double cost = static_cast<double>(n) * std::ceil(std::log2(static_cast<double>(n)));
    Sandbox::from(L).charge(static_cast<std::uint64_t>(std::min(cost, 1e19)));
  }
  return original(L)(L);
}

// table.unpack(t [, i [, j]]): j - i + 1 values.
int guarded_unpack(lua_State* L) {
  const lua_Integer i = luaL_optinteger(L, 2, 1);
  const lua_Integer j = lua_isnoneornil(L, 3) ? luaL_len(L, 1) : luaL_checkinteger(L, 3);
  Sandbox::from(L).charge(span(i, j));
  return original(L)(L);
}

// table.concat(t [, sep [, i [, j]]]) as in Lua, but each element costs an instruction and
// the result may not grow past the size cap.
int sandbox_concat(lua_State* L) {
  Sandbox& box = Sandbox::from(L);
  luaL_checktype(L, 1, LUA_TTABLE);
  std::size_t lsep = 0;
  const char* sep = luaL_optlstring(L, 2, "", &lsep);
  const lua_Integer first = luaL_optinteger(L, 3, 1);
  const lua_Integer last = lua_isnoneornil(L, 4) ? luaL_len(L, 1) : luaL_checkinteger(L, 4);
  box.charge(span(first, last));
  const std::size_t cap = box.limits().string_bytes;
  luaL_Buffer b;
  luaL_buffinit(L, &b);
  std::size_t total = 0;
  for (lua_Integer i = first; i <= last; ++i) {
    lua_geti(L, 1, i);
    if (!lua_isstring(L, -1))
      return luaL_error(L, "invalid value (at index %I) in table for 'concat'", static_cast<LUAI_UACINT>(i));
    std::size_t len = 0;
    lua_tolstring(L, -1, &len);
    total += len + (i < last ? lsep : 0);
    if (total > cap)
      box.violation(Rule::size_cap,
                    "table.concat: the result would be over the cap of " + byte_text(cap));
    luaL_addvalue(&b);
    if (i < last) luaL_addlstring(&b, sep, lsep);
    if (i == last) break;  // last may be the largest integer
  }
  luaL_pushresult(&b);
  return 1;
}

}  // namespace

void install_table(lua_State* L) {
  lua_getglobal(L, LUA_TABLIBNAME);
  const int t = lua_gettop(L);
  wrap_function(L, t, "insert", guarded_insert);
  wrap_function(L, t, "remove", guarded_remove);
  wrap_function(L, t, "move", guarded_move);
  wrap_function(L, t, "sort", guarded_sort);
  wrap_function(L, t, "unpack", guarded_unpack);
  lua_pushcfunction(L, sandbox_concat);
  lua_setfield(L, t, "concat");
  lua_pop(L, 1);
}

}  // namespace pourlab::script
