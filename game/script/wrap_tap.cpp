// `tap` values of a task script: switching a tap and its rate. A tap with a schedule
// (scene:add_tap{schedule = ...}) follows it until the script switches it by hand.
#include <lua.hpp>

#include "script/lua_checks.hpp"
#include "script/lua_userdata.hpp"
#include "script/wrap_scene.hpp"

namespace pourlab::script {
namespace {

struct Bound {
  SceneBinding& scene;
  liquid::World& world;
  liquid::TapId id;
  int index;
};

Bound self(lua_State* L, const char* fn) {
  TapHandle& t = check_udata<TapHandle>(L, fn, 1, kTapType);
  return {*t.scene, *t.scene->world, t.scene->world->tap_id(static_cast<std::size_t>(t.index)), t.index};
}

// tap:name() -> string
int l_name(lua_State* L) {
  return bound(L, "tap:name", [&] {
    auto b = self(L, "tap:name");
    lua_pushstring(L, b.world.tap(b.id).name.c_str());
    return 1;  // Stack: +1
  });
}

// tap:turn_on() / tap:turn_off(): by hand from now on (drops the tap's schedule)
int switch_tap(lua_State* L, const char* fn, bool on) {
  return bound(L, fn, [&] {
    auto b = self(L, fn);
    b.scene.schedules.at(static_cast<std::size_t>(b.index)).intervals.clear();
    b.world.set_tap(b.id, on);
    return 0;  // Stack: unchanged
  });
}
int l_turn_on(lua_State* L) { return switch_tap(L, "tap:turn_on", true); }
int l_turn_off(lua_State* L) { return switch_tap(L, "tap:turn_off", false); }

// tap:is_on() -> boolean
int l_is_on(lua_State* L) {
  return bound(L, "tap:is_on", [&] {
    auto b = self(L, "tap:is_on");
    lua_pushboolean(L, b.world.tap(b.id).on);
    return 1;  // Stack: +1
  });
}

// tap:rate() -> cc/s; tap:set_rate(cc_per_s)
int l_rate(lua_State* L) {
  return bound(L, "tap:rate", [&] {
    auto b = self(L, "tap:rate");
    lua_pushnumber(L, b.world.tap(b.id).rate_cc_s);
    return 1;  // Stack: +1
  });
}

int l_set_rate(lua_State* L) {
  const char* fn = "tap:set_rate";
  return bound(L, fn, [&] {
    auto b = self(L, fn);
    b.world.set_tap_rate(b.id, check_number_in(L, fn, 2, "rate", 0, 1e5));
    return 0;  // Stack: unchanged
  });
}

int l_tostring(lua_State* L) {
  TapHandle* t = test_udata<TapHandle>(L, 1, kTapType);
  if (t && t->scene->world)
    lua_pushfstring(L, "tap '%s'", t->scene->world->tap(t->scene->world->tap_id(t->index)).name.c_str());
  else
    lua_pushstring(L, "tap");
  return 1;
}

}  // namespace

void register_tap_type(lua_State* L) {
  static const luaL_Reg methods[] = {{"name", l_name},   {"turn_on", l_turn_on}, {"turn_off", l_turn_off},
                                     {"is_on", l_is_on}, {"rate", l_rate},       {"set_rate", l_set_rate},
                                     {nullptr, nullptr}};
  static const luaL_Reg meta[] = {{"__tostring", l_tostring}, {nullptr, nullptr}};
  register_type<TapHandle>(L, kTapType, methods, meta);
}

void push_tap(lua_State* L, SceneBinding& scene, int index) { push_new<TapHandle>(L, kTapType, TapHandle{&scene, index}); }

}  // namespace pourlab::script
