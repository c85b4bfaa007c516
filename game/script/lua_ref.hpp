#pragma once
// LuaRef: keeps one Lua value alive from C++ (a slot in the registry), e.g. the task table
// or its update function. Movable, not copyable; must be destroyed before its Sandbox.
#include <lua.hpp>

namespace pourlab::script {

class LuaRef {
 public:
  LuaRef() = default;
  /// Pops the top of the stack into a new reference (nil makes an empty one).
  static LuaRef pop(lua_State* L) {
    LuaRef r;
    r.L_ = L;
    r.ref_ = luaL_ref(L, LUA_REGISTRYINDEX);
    return r;
  }
  LuaRef(LuaRef&& o) noexcept : L_(o.L_), ref_(o.ref_) { o.ref_ = LUA_NOREF; }
  LuaRef& operator=(LuaRef&& o) noexcept {
    if (this != &o) {
      reset();
      L_ = o.L_;
      ref_ = o.ref_;
      o.ref_ = LUA_NOREF;
    }
    return *this;
  }
  LuaRef(const LuaRef&) = delete;
  LuaRef& operator=(const LuaRef&) = delete;
  ~LuaRef() { reset(); }

  /// Pushes the value on L (the state it came from, or a thread of it); nil when empty.
  void push(lua_State* L) const {
    if (empty())
      lua_pushnil(L);
    else
      lua_rawgeti(L, LUA_REGISTRYINDEX, ref_);
  }
  bool empty() const { return L_ == nullptr || ref_ == LUA_NOREF || ref_ == LUA_REFNIL; }
  void reset() {
    if (L_ != nullptr && ref_ != LUA_NOREF) luaL_unref(L_, LUA_REGISTRYINDEX, ref_);
    ref_ = LUA_NOREF;
  }

 private:
  lua_State* L_ = nullptr;
  int ref_ = LUA_NOREF;
};

}  // namespace pourlab::script
