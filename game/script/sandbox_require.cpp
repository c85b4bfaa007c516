// require of modules under scripts/lib/ only: a dotted name ("util", "lib.util",
// "geo.shapes") maps to scripts/lib/util.lua or scripts/lib/geo/shapes.lua; no paths, no
// "..", no C modules, no file outside scripts/lib/ even through a symbolic link (the path
// rule every file a script names obeys: sandbox_path.hpp). Each module
// runs once, in the sandbox, under the caller's budget; its chunk name is its path.
#include <filesystem>
#include <string>

#include "core/file_io.hpp"
#include "script/lua_checks.hpp"
#include "script/sandbox_internal.hpp"
#include "script/sandbox_path.hpp"

namespace pourlab::script {

namespace {

constexpr const char* kModules = "pourlab.modules";  // registry: name -> module value
constexpr const char* kLoading = "pourlab.loading";  // sentinel while a module runs

bool is_identifier(std::string_view s) {
  if (s.empty() || s.size() > 64) return false;
  const auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!alpha(s[0])) return false;
  for (char c : s)
    if (!alpha(c) && !(c >= '0' && c <= '9')) return false;
  return true;
}

// "lib.geo.shapes" -> "geo/shapes", or "" when the name is not a module name.
std::string module_path(std::string_view name) {
  if (name.starts_with("lib.")) name.remove_prefix(4);
  std::string out;
  while (true) {
    const std::size_t dot = name.find('.');
    const std::string_view part = name.substr(0, dot);
    if (!is_identifier(part)) return {};
    out.append(part);
    if (dot == std::string_view::npos) return out;
    out += '/';
    name.remove_prefix(dot + 1);
  }
}

int sandbox_require(lua_State* L) {
  Sandbox& box = Sandbox::from(L);
  const std::string name = luaL_checkstring(L, 1);
  const std::string rel = module_path(name);
  if (rel.empty())
    box.violation(Rule::sandbox, "require: '" + name +
                                     "' is not a module name; task scripts may only require "
                                     "modules under scripts/lib/ by name, e.g. require('util') (sandbox)");
  lua_getfield(L, LUA_REGISTRYINDEX, kModules);  // [name modules]
  const int modules = lua_gettop(L);
  if (lua_getfield(L, modules, rel.c_str()) != LUA_TNIL) {
    if (lua_type(L, -1) == LUA_TLIGHTUSERDATA)
      return luaL_error(L, "require: module '%s' requires itself (a cycle)", name.c_str());
    return 1;
  }
  lua_pop(L, 1);

  const std::filesystem::path lib = box.scripts_dir() / "lib";
  const std::string shown =
      (box.scripts_dir().filename() / "lib" / (rel + ".lua")).generic_string();
  std::string source;
  ScriptPath where;
  guarded(L, "require", [&] {
    where = resolve_script_path((std::filesystem::path(rel + ".lua")).generic_string(), {lib});
    // Read under the task file cap: a FIFO or device in scripts/lib/ is refused, never read.
    if (where.found && where.refused.empty()) source = read_file(where.file, kMaxTaskFileBytes, "module " + shown);
    return 0;
  });
  if (!where.found && !where.refused.empty())
    box.violation(Rule::sandbox, "require: '" + name + "': the module's path " + where.refused + " (sandbox)");
  if (!where.found) return luaL_error(L, "require: module '%s' not found: no file %s", name.c_str(), shown.c_str());
  if (!where.refused.empty())
    box.violation(Rule::sandbox, "require: " + shown + " leads outside scripts/lib/ (sandbox)");
  if (!source.empty() && source[0] == LUA_SIGNATURE[0])
    box.violation(Rule::sandbox, "require: " + shown + " is a binary chunk; modules are Lua source (sandbox)");
  box.charge(source.size() / 16);  // compiling costs about one instruction per few bytes

  lua_pushlightuserdata(L, const_cast<char*>(kLoading));
  lua_setfield(L, modules, rel.c_str());
  const std::string chunk = "@" + shown;
  Sandbox::Hooks::loaded(box, shown);
  if (luaL_loadbufferx(L, source.data(), source.size(), chunk.c_str(), "t") != LUA_OK) {
    lua_pushnil(L);
    lua_setfield(L, modules, rel.c_str());
    return lua_error(L);  // the message already reads "scripts/lib/x.lua:3: ..."
  }
  lua_pushstring(L, name.c_str());
  lua_pushstring(L, shown.c_str());
  if (lua_pcall(L, 2, 1, 0) != LUA_OK) {  // forget the sentinel, then pass the error on
    lua_pushnil(L);
    lua_setfield(L, modules, rel.c_str());
    if (Sandbox::Hooks::aborting(box)) Sandbox::Hooks::raise_again(L);
    return lua_error(L);  // with the module's position in the message
  }
  if (lua_isnil(L, -1)) {
    lua_pop(L, 1);
    lua_pushboolean(L, 1);
  }
  lua_pushvalue(L, -1);
  lua_setfield(L, modules, rel.c_str());
  return 1;
}

}  // namespace

void install_require(lua_State* L) {
  lua_newtable(L);
  lua_setfield(L, LUA_REGISTRYINDEX, kModules);
  lua_pushcfunction(L, sandbox_require);
  lua_setglobal(L, "require");
}

}  // namespace pourlab::script
