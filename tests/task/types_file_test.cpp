// scripts/types/pourlab.lua, the editors' description of the task API, against the API
// itself: every method bound on Scene, Vessel, Tap and Body (read from a live Lua state's
// metatables), every function of scripts/lib, and every task key and handler the runtime
// accepts must be described, and nothing described may be missing from them.
#include <gtest/gtest.h>
#include <lua.hpp>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "script/sandbox.hpp"
#include "script/wrap_scene.hpp"
#include "task_test_support.hpp"

namespace pourlab::task {
namespace {

using Names = std::map<std::string, std::set<std::string>>;  // class or module -> names

std::string types_text() {
  std::ifstream in(testing::scripts_dir() / "types" / "pourlab.lua");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// "function Scene:add_vessel(" and "function scoring.clamp(" lines, and the ---@field lines
// of ---@class Task.
Names described() {
  Names out;
  std::istringstream in(types_text());
  const std::regex fn(R"(^function (\w+)[:.](\w+)\()"), field(R"(^---@field (\w+)\??)"), cls(R"(^---@class (\w+))");
  std::string line, current;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, fn)) out[m[1]].insert(m[2]);
    if (std::regex_search(line, m, cls)) current = m[1];
    else if (current == "Task" && std::regex_search(line, m, field)) out["Task"].insert(m[1]);
  }
  return out;
}

std::set<std::string> keys_of_table(lua_State* L, int t) {
  std::set<std::string> keys;
  lua_pushnil(L);
  while (lua_next(L, t) != 0) {
    if (lua_type(L, -2) == LUA_TSTRING && lua_type(L, -1) == LUA_TFUNCTION) keys.insert(lua_tostring(L, -2));
    lua_pop(L, 1);
  }
  return keys;
}

TEST(TypesFile, DescribesEveryBoundMethodAndNothingElse) {
  script::SandboxOptions o;
  o.scripts_dir = testing::scripts_dir();
  script::Sandbox box(o);
  lua_State* L = box.state();
  script::open_scene_bindings(L);
  const Names d = described();
  for (const char* type : {script::kSceneType, script::kVesselType, script::kTapType, script::kBodyType}) {
    luaL_getmetatable(L, type);
    lua_pushliteral(L, "__index");
    lua_rawget(L, -2);
    const auto bound = keys_of_table(L, lua_gettop(L));
    lua_settop(L, 0);
    ASSERT_FALSE(bound.empty()) << type;
    const auto it = d.find(type);
    ASSERT_NE(it, d.end()) << "pourlab.lua has no class " << type;
    for (const auto& m : bound) EXPECT_TRUE(it->second.count(m)) << "pourlab.lua lacks " << type << ":" << m;
    for (const auto& m : it->second) EXPECT_TRUE(bound.count(m)) << "pourlab.lua names " << type << ":" << m << ", which is not bound";
  }
  for (const char* lib : {"scoring", "poses"}) {
    box.run_string(std::string("return require('") + lib + "')", "types_test", 1);
    const auto real = keys_of_table(L, lua_gettop(L));
    lua_settop(L, 0);
    const auto it = d.find(lib);
    ASSERT_NE(it, d.end()) << "pourlab.lua has no module " << lib;
    for (const auto& f : real) EXPECT_TRUE(it->second.count(f)) << "pourlab.lua lacks " << lib << "." << f;
    for (const auto& f : it->second) EXPECT_TRUE(real.count(f)) << "pourlab.lua names " << lib << "." << f << ", which does not exist";
  }
}

TEST(TypesFile, DescribesEveryTaskKeyTheRuntimeAccepts) {
  const auto task = described().at("Task");
  const std::string ok = "function task.setup() end function task.score() return {score = 0, passed = false} end\n";
  // Every key described is accepted...
  for (const auto& key : task) {
    if (key == "title" || key == "brief" || key == "time_limit" || key == "setup" || key == "score") continue;
    const auto e = testing::error_of("key_" + key, "local task = { title = 't', brief = 'b', time_limit = 1 }\n" + ok +
                                                       "task." + key + " = function() return {x = 0, y = 0, z = 0} end\nreturn task\n", 0.05);
    EXPECT_FALSE(e && e->find("unknown") != std::string::npos) << key << ": " << *e;
  }
  // ... and every handler the runtime names is described (the runtime lists them when one is
  // unknown).
  const auto e = testing::error_of("bad_handler", "local task = { title = 't', brief = 'b', time_limit = 1 }\n" + ok +
                                                      "function task.on_zzz() end\nreturn task\n");
  ASSERT_TRUE(e.has_value());
  const auto list = e->substr(e->find("the handlers are ") + 17);
  const std::regex handler(R"(on_\w+)");
  int n = 0;
  for (auto it = std::sregex_iterator(list.begin(), list.end(), handler); it != std::sregex_iterator(); ++it, ++n)
    EXPECT_TRUE(task.count(it->str())) << "pourlab.lua's Task lacks " << it->str();
  EXPECT_GE(n, 10);
  for (const char* key : {"title", "brief", "time_limit", "setup", "score", "update", "demo"})
    EXPECT_TRUE(task.count(key)) << key;
}

}  // namespace
}  // namespace pourlab::task
