// Metatables for engine types (lua_userdata.hpp).
#include "script/lua_userdata.hpp"

namespace pourlab::script::detail {

int udata_tostring(lua_State* L) {
  // "Vessel" rather than "Vessel: 0x5581...": an address would differ between runs and
  // make printed output (and anything a script derives from it) non-deterministic.
  lua_pushstring(L, type_name(L, 1).c_str());
  return 1;
}

void register_metatable(lua_State* L, const char* type, const luaL_Reg* methods,
                        const luaL_Reg* metamethods, lua_CFunction gc) {
  luaL_newmetatable(L, type);  // also sets __name = type        [mt]
  lua_newtable(L);             //                                [mt methods]
  if (methods != nullptr) luaL_setfuncs(L, methods, 0);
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
