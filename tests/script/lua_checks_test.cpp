// The argument checks and userdata helpers the bindings use (lua_checks.hpp,
// lua_userdata.hpp): the exact messages, and that C++ errors become script errors.
#include <string>

#include <gtest/gtest.h>

#include <lua.hpp>

#include "core/errors.hpp"
#include "script/lua_checks.hpp"
#include "script/lua_ref.hpp"
#include "script/lua_userdata.hpp"
#include "script/sandbox.hpp"
#include "script_test_support.hpp"

namespace pourlab::script {
namespace {

// scene:add_vessel(shape, volume [, opts]) -- a stand-in binding exercising the checks.
int l_add_vessel(lua_State* L) {
  return guarded(L, "scene:add_vessel", [&] {
    const std::string shape = check_string(L, "scene:add_vessel", 2, "shape");
    const double volume = check_number_in(L, "scene:add_vessel", 3, "volume", 0, 1000);
    double x = 0;
    if (!lua_isnoneornil(L, 4)) {
      check_table(L, "scene:add_vessel", 4, "opts");
      x = field_number(L, "scene:add_vessel", 4, "x", -1.0);
    }
    if (shape == "throw") throw InputError("unknown shape 'throw'");
    lua_pushnumber(L, volume + x);
    return 1;
  });
}

int l_pour_model(lua_State* L) {
  const std::size_t i = check_choice(L, "scene:set_pour_model", 2, "pour model",
                                     {"instant", "weir"});
  lua_pushinteger(L, static_cast<lua_Integer>(i));
  return 1;
}

int l_position(lua_State* L) {
  const auto v = check_number_array(L, "vessel:move", 2, "position", 3);
  push_number_record(L, {{"x", v[0]}, {"y", v[1]}, {"z", v[2]}});
  return 1;
}

class Checks : public ::testing::Test {
 protected:
  Checks() : box_(test::test_options()) {
    lua_State* L = box_.state();
    lua_newtable(L);
    lua_pushcfunction(L, l_add_vessel);
    lua_setfield(L, -2, "add_vessel");
    lua_pushcfunction(L, l_pour_model);
    lua_setfield(L, -2, "set_pour_model");
    lua_pushcfunction(L, l_position);
    lua_setfield(L, -2, "move");
    box_.set_global("scene");
  }
  std::string error(const std::string& code) {
    auto e = test::error_of(box_, code);
    return e ? e->what() : "no error";
  }
  Sandbox box_;
};

TEST_F(Checks, MessagesNameTheFunctionTheArgumentAndWhatCame) {
  EXPECT_EQ(error("scene:add_vessel(nil, 1)"),
            "test:1: scene:add_vessel: argument 2 'shape' must be a string, got nil");
  EXPECT_EQ(error("scene:add_vessel('cup', '5')"),
            "test:1: scene:add_vessel: argument 3 'volume' must be a number, got string");
  EXPECT_EQ(error("scene:add_vessel('cup', 0/0)"),
            "test:1: scene:add_vessel: argument 3 'volume' must be a finite number, got nan");
  EXPECT_EQ(error("scene:add_vessel('cup', 5000)"),
            "test:1: scene:add_vessel: argument 3 'volume' must be between 0 and 1000, got 5000");
  EXPECT_EQ(error("scene:add_vessel('cup', 5, {x = 'left'})"),
            "test:1: scene:add_vessel: field 'x' of argument 4 must be a finite number, got string");
  EXPECT_EQ(error("\n\nscene:set_pour_model('x')"),
            "test:3: scene:set_pour_model: invalid pour model 'x', expected one of: instant, weir");
  EXPECT_EQ(error("scene:move({1, 2})"),
            "test:1: vessel:move: argument 2 'position' must hold 3 numbers, got 2");
  EXPECT_EQ(error("scene:move({1, 2, 'z'})"),
            "test:1: vessel:move: element 3 of argument 2 'position' must be a finite number, got string");
}

TEST_F(Checks, GoodArgumentsPass) {
  lua_State* L = box_.state();
  ASSERT_EQ(box_.run_string("return scene:add_vessel('cup', 5, {x = 2}), scene:add_vessel('cup', 5),"
                            " scene:set_pour_model('weir'), scene:move({1, 2, 3}).z",
                            "test", 4),
            4);
  EXPECT_EQ(lua_tonumber(L, 1), 7);
  EXPECT_EQ(lua_tonumber(L, 2), 5);
  EXPECT_EQ(lua_tointeger(L, 3), 1);
  EXPECT_EQ(lua_tonumber(L, 4), 3);
}

TEST_F(Checks, ACppExceptionBecomesAnErrorAtTheScriptsLine) {
  EXPECT_EQ(error("local a = 1\nscene:add_vessel('throw', 1)"),
            "test:2: scene:add_vessel: unknown shape 'throw'");
}

struct Counter {
  int* destroyed;
  int value;
  ~Counter() { ++*destroyed; }
};

int l_counter_get(lua_State* L) {
  Counter& c = check_udata<Counter>(L, "counter:get", 1, "Counter");
  lua_pushinteger(L, c.value);
  return 1;
}

TEST(Userdata, MethodsLockedMetatableAndDestructor) {
  int destroyed = 0;
  {
    Sandbox box(test::test_options());
    lua_State* L = box.state();
    static const luaL_Reg methods[] = {{"get", l_counter_get}, {nullptr, nullptr}};
    register_type<Counter>(L, "Counter", methods);
    push_new<Counter>(L, "Counter", &destroyed, 41);
    box.set_global("counter");
    ASSERT_EQ(box.run_string("return counter:get() + 1, getmetatable(counter), tostring(counter)",
                             "test", 3),
              3);
    EXPECT_EQ(lua_tointeger(L, 1), 42);
    EXPECT_STREQ(lua_tostring(L, 2), "Counter");
    EXPECT_STREQ(lua_tostring(L, 3), "Counter");
    lua_settop(L, 0);
    auto e = test::error_of(box, "return counter.get({})");
    ASSERT_TRUE(e.has_value());
    EXPECT_STREQ(e->what(), "test:1: counter:get: argument 1 'self' must be a Counter, got table");
    e = test::error_of(box, "setmetatable(counter, {})");
    ASSERT_TRUE(e.has_value());
    EXPECT_NE(e->message().find("table expected, got Counter"), std::string::npos) << e->what();
    EXPECT_EQ(destroyed, 0);
  }
  EXPECT_EQ(destroyed, 1);  // lua_close ran __gc, which ran ~Counter
}

TEST(LuaRefTest, KeepsAValueUntilReset) {
  Sandbox box(test::test_options());
  lua_State* L = box.state();
  box.run_string("return {answer = 42}", "test", 1);
  LuaRef ref = LuaRef::pop(L);
  EXPECT_EQ(lua_gettop(L), 0);
  lua_gc(L, LUA_GCCOLLECT, 0);
  ref.push(L);
  lua_getfield(L, -1, "answer");
  EXPECT_EQ(lua_tointeger(L, -1), 42);
  lua_settop(L, 0);
  LuaRef moved = std::move(ref);
  EXPECT_TRUE(ref.empty());
  EXPECT_FALSE(moved.empty());
  moved.reset();
  EXPECT_TRUE(moved.empty());
}

TEST(InvalidChoice, ListsTheChoices) {
  const std::string_view choices[] = {"hemisphere", "box", "cylinder", "frustum"};
  EXPECT_EQ(invalid_choice("shape", "cone", choices),
            "invalid shape 'cone', expected one of: hemisphere, box, cylinder, frustum");
}

}  // namespace
}  // namespace pourlab::script
