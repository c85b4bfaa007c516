// math.random and math.randomseed bound to the engine's seeded generator, so a replay
// draws the same numbers (docs/conventions.md: random numbers come from the world's
// generator). Same contract as Lua 5.4's math.random.
#include <string>

#include "script/lua_checks.hpp"
#include "script/sandbox_internal.hpp"

namespace pourlab::script {

namespace {

// A uniform integer in [0, lim] from 64-bit draws: mask to the smallest 2^b - 1 >= lim and
// reject draws above lim (unbiased; fewer than two draws on average).
std::uint64_t project(Sandbox& box, std::uint64_t lim) {
  std::uint64_t r = Sandbox::Hooks::random_bits(box);
  if ((lim & (lim + 1)) == 0) return r & lim;  // lim + 1 is a power of two (or 2^64)
  std::uint64_t mask = lim;
  for (int shift = 1; shift < 64; shift <<= 1) mask |= mask >> shift;
  while ((r &= mask) > lim) r = Sandbox::Hooks::random_bits(box);
  return r;
}

int random_impl(lua_State* L) {
  Sandbox& box = Sandbox::from(L);
  lua_Integer low = 0;
  lua_Integer up = 0;
  switch (lua_gettop(L)) {
    case 0: {
      // The top 53 bits as a double in [0, 1).
      const std::uint64_t r = Sandbox::Hooks::random_bits(box);
      lua_pushnumber(L, static_cast<lua_Number>(r >> 11) * 0x1.0p-53);
      return 1;
    }
    case 1:
      low = 1;
      up = luaL_checkinteger(L, 1);
      if (up == 0) {  // math.random(0): all 64 bits as an integer
        lua_pushinteger(L, static_cast<lua_Integer>(Sandbox::Hooks::random_bits(box)));
        return 1;
      }
      break;
    case 2:
      low = luaL_checkinteger(L, 1);
      up = luaL_checkinteger(L, 2);
      break;
    default:
      return luaL_error(L, "wrong number of arguments");
  }
  luaL_argcheck(L, low <= up, lua_gettop(L) == 1 ? 1 : 2, "interval is empty");
  const std::uint64_t span = static_cast<std::uint64_t>(up) - static_cast<std::uint64_t>(low);
  lua_pushinteger(L, static_cast<lua_Integer>(project(box, span) +
                                              static_cast<std::uint64_t>(low)));
  return 1;
}

// The engine's generator is C++ and may throw: guarded() makes that a script error.
int sandbox_random(lua_State* L) {
  return guarded(L, "math.random", [&] { return random_impl(L); });
}

int sandbox_randomseed(lua_State* L) {
  Sandbox& box = Sandbox::from(L);
  if (lua_isnone(L, 1))
    box.violation(Rule::sandbox,
                  "math.randomseed() needs a seed: task scripts have no clock to seed from (sandbox)");
  const lua_Integer n = lua_type(L, 1) == LUA_TNUMBER && lua_isinteger(L, 1)
                            ? lua_tointeger(L, 1)
                            : static_cast<lua_Integer>(luaL_checknumber(L, 1));
  bool seeded = false;
  guarded(L, "math.randomseed", [&] {
    seeded = Sandbox::Hooks::random_seed(box, static_cast<std::uint64_t>(n));
    return 0;
  });
  if (!seeded)
    box.violation(Rule::sandbox,
                  "math.randomseed is not available here: the engine seeds the generator (sandbox)");
  return 0;
}

}  // namespace

void install_random(lua_State* L) {
  lua_getglobal(L, LUA_MATHLIBNAME);
  lua_pushcfunction(L, sandbox_random);
  lua_setfield(L, -2, "random");
  lua_pushcfunction(L, sandbox_randomseed);
  lua_setfield(L, -2, "randomseed");
  lua_pop(L, 1);
}

}  // namespace pourlab::script
