#pragma once
// Metatable-based userdata for engine types: a C++ value T lives inside a Lua userdata,
// its methods are a luaL_Reg table reached through __index, __gc runs ~T, and the metatable
// is locked (__metatable) so a script can neither read nor replace it.
//
//   struct VesselHandle { World* world; VesselId id; };        // a handle, not the vessel
//   register_type<VesselHandle>(L, "Vessel", vessel_methods);    // once, at startup
//   push_new<VesselHandle>(L, "Vessel", VesselHandle{&world, id});
//   VesselHandle& v = check_udata<VesselHandle>(L, "vessel:volume", 1, "Vessel");
//
// The userdata owns T; if T points into the engine, the engine must outlive the sandbox or T
// must be a handle that detects a stale target (an id that carries a generation, docs/architecture.md, "Rules").
#include <new>
#include <string>
#include <utility>

#include <lua.hpp>

#include "script/lua_checks.hpp"

namespace pourlab::script {

namespace detail {
template <class T>
int destroy_udata(lua_State* L) {
  // __gc may see a userdata twice only if resurrected; our objects never are.
  static_cast<T*>(lua_touserdata(L, 1))->~T();
  return 0;
}
int udata_tostring(lua_State* L);
void register_metatable(lua_State* L, const char* type, const luaL_Reg* methods,
                        const luaL_Reg* metamethods, lua_CFunction gc);
}  // namespace detail

/// Creates the metatable `type` (e.g. "Vessel"): methods under __index, optional extra
/// metamethods (__eq, __tostring, ...), __gc calling ~T, __name = type, __metatable locked.
/// Leaves the stack unchanged. Call once per type, before pushing any value of it.
template <class T>
void register_type(lua_State* L, const char* type, const luaL_Reg* methods,
                   const luaL_Reg* metamethods = nullptr) {
  detail::register_metatable(L, type, methods, metamethods, &detail::destroy_udata<T>);
}

/// Pushes a new userdata of `type` holding T(args...). Stack: +1.
template <class T, class... Args>
T& push_new(lua_State* L, const char* type, Args&&... args) {
  void* mem = lua_newuserdatauv(L, sizeof(T), 0);
  T* obj = new (mem) T(std::forward<Args>(args)...);
  luaL_setmetatable(L, type);
  return *obj;
}

/// The T at `arg`, or "fn: argument N 'name' must be a TYPE, got ..." raised.
template <class T>
T& check_udata(lua_State* L, const char* fn, int arg, const char* type,
               const char* name = "self") {
  void* p = luaL_testudata(L, arg, type);
  if (p == nullptr) arg_error(L, fn, arg, name, std::string("a ") + type);
  return *static_cast<T*>(p);
}

/// The T at `arg` if it is one, else nullptr.
template <class T>
T* test_udata(lua_State* L, int arg, const char* type) {
  return static_cast<T*>(luaL_testudata(L, arg, type));
}

}  // namespace pourlab::script
