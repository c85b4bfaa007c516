// pairs in a fixed order. Lua's own order for string keys depends on a hash seed that Lua
// takes from the clock and from addresses when the state is made (luai_makeseed), so two
// runs of the same script could visit a table's fields in different orders -- and, say, sum
// a score's breakdown in a different order and get a different last bit. Replays must be
// identical, so pairs visits: integer and float keys in ascending order, then string keys in
// byte order, then false, true, then any other keys (tables, functions) in Lua's order,
// which scripts must not rely on (docs/sandbox.md). `next` itself is Lua's.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string_view>
#include <vector>

#include "script/sandbox_internal.hpp"

namespace pourlab::script {

namespace {

struct Key {
  int rank;  // 0 number, 1 string, 2 boolean, 3 other
  double number;
  bool is_int;
  lua_Integer integer;
  std::string_view text;
  int slot;  // index in the snapshot table (Lua's order)
};

bool key_less(const Key& a, const Key& b) {
  if (a.rank != b.rank) return a.rank < b.rank;
  switch (a.rank) {
    case 0:
      if (a.is_int && b.is_int) return a.integer < b.integer;
      if (a.number != b.number) return a.number < b.number;
      return a.slot < b.slot;
    case 1: return a.text < b.text;
    case 2: return a.number < b.number;
    default: return a.slot < b.slot;
  }
}

// The iterator: upvalue 1 = the keys in order, upvalue 2 = how many were visited.
int ordered_next(lua_State* L) {
  const lua_Integer n = static_cast<lua_Integer>(lua_rawlen(L, lua_upvalueindex(1)));
  lua_Integer i = lua_tointeger(L, lua_upvalueindex(2));
  while (i < n) {
    ++i;
    lua_rawgeti(L, lua_upvalueindex(1), i);  // [t ctl key]
    lua_pushvalue(L, -1);
    lua_rawget(L, 1);  //                       [t ctl key value]
    if (!lua_isnil(L, -1)) {  // skip fields set to nil during the traversal
      lua_pushinteger(L, i);
      lua_replace(L, lua_upvalueindex(2));
      return 2;
    }
    lua_pop(L, 2);
  }
  lua_pushinteger(L, i);
  lua_replace(L, lua_upvalueindex(2));
  lua_pushnil(L);
  return 1;
}

int ordered_pairs(lua_State* L) {
  if (luaL_getmetafield(L, 1, "__pairs") != LUA_TNIL) {  // as Lua: the metamethod decides
    lua_pushvalue(L, 1);
    lua_call(L, 1, 3);
    return 3;
  }
  luaL_checktype(L, 1, LUA_TTABLE);
  lua_settop(L, 1);
  lua_newtable(L);  // [t snapshot]
  std::vector<Key> keys;
  int slot = 0;
  lua_pushnil(L);
  while (lua_next(L, 1) != 0) {  // [t snapshot key value]
    lua_pop(L, 1);
    ++slot;
    lua_pushvalue(L, -1);
    lua_rawseti(L, 2, slot);  // the snapshot keeps the key (and its string) alive
    Key k{3, 0, false, 0, {}, slot};
    switch (lua_type(L, -1)) {
      case LUA_TNUMBER:
        k.rank = 0;
        k.is_int = lua_isinteger(L, -1) != 0;
        k.integer = k.is_int ? lua_tointeger(L, -1) : 0;
        k.number = lua_tonumber(L, -1);
        break;
      case LUA_TSTRING: {
        std::size_t len = 0;
        const char* s = lua_tolstring(L, -1, &len);
        k.rank = 1;
        k.text = std::string_view(s, len);
        break;
      }
      case LUA_TBOOLEAN:
        k.rank = 2;
        k.number = lua_toboolean(L, -1);
        break;
      default: break;
    }
    keys.push_back(k);
  }
  const double n = static_cast<double>(keys.size());
  Sandbox::from(L).charge(static_cast<std::uint64_t>(n * (1 + std::log2(n + 1))));
  std::sort(keys.begin(), keys.end(), key_less);
  lua_createtable(L, static_cast<int>(keys.size()), 0);  // [t snapshot ordered]
  for (std::size_t i = 0; i < keys.size(); ++i) {
    lua_rawgeti(L, 2, keys[i].slot);
    lua_rawseti(L, 3, static_cast<lua_Integer>(i + 1));
  }
  lua_pushinteger(L, 0);
  lua_pushcclosure(L, ordered_next, 2);  // [t snapshot iter]
  lua_pushvalue(L, 1);
  lua_pushnil(L);
  return 3;
}

}  // namespace

void install_pairs(lua_State* L) {
  lua_pushcfunction(L, ordered_pairs);
  lua_setglobal(L, "pairs");
}

}  // namespace pourlab::script
