// Metatables for engine types (lua_userdata.hpp).
#include "script/lua_userdata.hpp"

#include <algorithm>
#include <string_view>
#include <vector>

#include "script/did_you_mean.hpp"

namespace pourlab::script::detail {

int udata_tostring(lua_State* L) {
  // "Vessel" rather than "Vessel: 0x5581...": an address would differ between runs and
  // make printed output (and anything a script derives from it) non-deterministic.
  lua_pushstring(L, type_name(L, 1).c_str());
  return 1;
}

// __index of a type's methods table, consulted only for a name it does not hold: calling a
// method that does not exist names the type's methods (and the nearest), instead of Lua's
// "attempt to call a nil value". Upvalues: the type's name, the methods table.
int missing_method(lua_State* L) {
  const char* type = lua_tostring(L, lua_upvalueindex(1));
  std::string key;
  if (lua_type(L, 2) == LUA_TSTRING) key = lua_tostring(L, 2);
  else key.append("(").append(type_name(L, 2)).append(")");
  std::vector<std::string> names;
  lua_pushnil(L);
  while (lua_next(L, lua_upvalueindex(2)) != 0) {
    if (lua_type(L, -2) == LUA_TSTRING) names.emplace_back(lua_tostring(L, -2));
    lua_pop(L, 1);
  }
  std::sort(names.begin(), names.end());
  const std::vector<std::string_view> known(names.begin(), names.end());
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  std::string lower(type);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  raise(L, lower + ":" + key, "a " + lower + " has no method or field '" + key + "'" + did_you_mean(key, known) +
                                   "; its methods are " + list);
}

void register_metatable(lua_State* L, const char* type, const luaL_Reg* methods,
                        const luaL_Reg* metamethods, lua_CFunction gc) {
  luaL_newmetatable(L, type);  // also sets __name = type        [mt]
  lua_newtable(L);             //                                [mt methods]
  if (methods != nullptr) luaL_setfuncs(L, methods, 0);
  lua_createtable(L, 0, 1);        //                            [mt methods mm]
  lua_pushstring(L, type);
  lua_pushvalue(L, -3);
  lua_pushcclosure(L, missing_method, 2);
  lua_setfield(L, -2, "__index");
  lua_setmetatable(L, -2);         //                            [mt methods]
  lua_setfield(L, -2, "__index");  //                            [mt]
  lua_pushcfunction(L, udata_tostring);
  lua_setfield(L, -2, "__tostring");
  if (metamethods != nullptr) luaL_setfuncs(L, metamethods, 0);  // may override __tostring
  lua_pushcfunction(L, gc);
  lua_setfield(L, -2, "__gc");
  // getmetatable(v) returns this string instead of the table, and setmetatable cannot
  // change it, so a script cannot swap methods or drop __gc.
  lua_pushstring(L, type);
  lua_setfield(L, -2, "__metatable");
  lua_pop(L, 1);  //                                            []
}

}  // namespace pourlab::script::detail
