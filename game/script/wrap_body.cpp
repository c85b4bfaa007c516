// `body` values of a task script (issue 19; docs/flow.md): scene:add_body{...} builds a
// flowing body in setup, scene:body(name) finds one, and a body answers what its liquid is
// doing at a point -- depth, surface, velocity, kind fractions -- and lets the script run its
// springs. Thin: check arguments, call the world, push results.
#include <algorithm>
#include <cmath>
#include <lua.hpp>
#include <numbers>
#include <string>

#include "script/lua_checks.hpp"
#include "script/lua_userdata.hpp"
#include "script/wrap_scene.hpp"

namespace pourlab::script {
namespace {

SceneBinding& scene_of(lua_State* L, const char* fn) { return *check_udata<SceneHandle>(L, fn, 1, kSceneType).scene; }

/// A field {a, b, c, d} of the table at `table`: a region x0, x1, z0, z1 (cm).
liquid::BodyRegion field_region(lua_State* L, const char* fn, int table, const char* key) {
  if (push_field(L, table, key) == LUA_TNIL) raise(L, fn, std::string("field '") + key + "' is missing: give {x0, x1, z0, z1} in cm");
  const auto a = check_number_array(L, fn, lua_gettop(L), key, 4);
  lua_pop(L, 1);
  return {a[0], a[1], a[2], a[3]};
}

/// Each element of the list field `key` (a table), called with its stack index.
template <class F>
void for_each_entry(lua_State* L, const char* fn, int table, const char* key, F&& f) {
  if (push_field(L, table, key) == LUA_TNIL) {
    lua_pop(L, 1);
    return;
  }
  const int list = lua_gettop(L);
  check_table(L, fn, list, key);
  const auto n = lua_rawlen(L, list);
  for (lua_Unsigned i = 1; i <= n; ++i) {
    lua_rawgeti(L, list, static_cast<lua_Integer>(i));  // Stack: list, entry
    f(lua_gettop(L), static_cast<int>(i));
    lua_pop(L, 1);
  }
  lua_pop(L, 1);  // Stack: as on entry
}

// --- scene:add_body{name, shape = "channel"|"basin"|"pot", origin = {x, y, z},
//                    grid = {nx, nz}, cell = cm, crest = {height, from, to},
//                    contents = {{region = {x0, x1, z0, z1}, level = cm, kind}, ...},
//                    inflows = {{name, region, rate, kind, on}, ...},
//                    outflows = {"x_min"|"x_max"|"z_min"|"z_max", ...}} -> body
int l_add_body(lua_State* L) {
  const char* fn = "scene:add_body";
  return bound(L, fn, [&] {
    SceneBinding& s = scene_of(L, fn);
    if (!s.in_setup) raise(L, fn, "only in setup(scene): the scene is built before the task starts");
    check_table(L, fn, 2, "body");
    check_fields(L, fn, 2, {"name", "shape", "origin", "grid", "cell", "crest", "contents", "inflows", "outflows"});
    liquid::BodyDef d;
    d.name = field_string(L, fn, 2, "name");
    if (d.name.empty()) raise(L, fn, "field 'name' must not be empty");
    const std::string shape = field_string(L, fn, 2, "shape", "channel");
    if (shape != "channel" && shape != "basin" && shape != "pot")
      raise(L, fn, "field 'shape' must be one of: channel, basin, pot (got '" + shape + "')");
    d.round = shape == "pot";
    if (push_field(L, 2, "origin") != LUA_TNIL) {
      const auto o = check_number_array(L, fn, lua_gettop(L), "origin", 3);
      d.origin = {o[0], o[1], o[2]};
    }
    lua_pop(L, 1);
    if (push_field(L, 2, "grid") == LUA_TNIL) raise(L, fn, "field 'grid' is missing: give {nx, nz} cells");
    const auto g = check_number_array(L, fn, lua_gettop(L), "grid", 2);
    lua_pop(L, 1);
    if (!(g[0] >= 1 && g[0] <= 1024 && g[1] >= 1 && g[1] <= 1024 && g[0] == std::floor(g[0]) && g[1] == std::floor(g[1])))
      raise(L, fn, "field 'grid' needs two whole numbers of cells, 1 to 1024 each");
    d.nx = static_cast<int>(g[0]);
    d.nz = static_cast<int>(g[1]);
    d.cell = field_number(L, fn, 2, "cell", 1.0);
    if (push_field(L, 2, "crest") != LUA_TNIL) {
      // A weir's crest: the bed rises as half a cosine from x = from to x = to (world cm) to
      // `height` and stays up beyond (a smooth crest: docs/flow.md, "Weir").
      const auto c = check_number_array(L, fn, lua_gettop(L), "crest", 3);
      if (!(c[0] >= 0 && c[0] <= 1000 && c[2] > c[1])) raise(L, fn, "field 'crest' needs {height 0..1000, from, to > from}");
      d.bed.resize(static_cast<std::size_t>(d.nx) * static_cast<std::size_t>(d.nz));
      for (int j = 0; j < d.nz; ++j)
        for (int i = 0; i < d.nx; ++i) {
          const double x = d.origin.x() + (i + 0.5) * d.cell;
          const double f = std::clamp((x - c[1]) / (c[2] - c[1]), 0.0, 1.0);
          d.bed[static_cast<std::size_t>(i) + static_cast<std::size_t>(d.nx) * j] = c[0] * 0.5 * (1.0 - std::cos(std::numbers::pi * f));
        }
    }
    lua_pop(L, 1);
    for_each_entry(L, fn, 2, "contents", [&](int e, int) {
      check_table(L, fn, e, "contents");
      liquid::BodyFill f;
      f.where = field_region(L, fn, e, "region");
      f.level = field_number(L, fn, e, "level");
      f.kind = s.kind(field_string(L, fn, e, "kind", "water"));
      d.contents.push_back(f);
    });
    for_each_entry(L, fn, 2, "inflows", [&](int e, int i) {
      check_table(L, fn, e, "inflows");
      liquid::BodyInflow in;
      in.name = field_string(L, fn, e, "name", "inflow" + std::to_string(i));
      in.where = field_region(L, fn, e, "region");
      in.rate_cc_s = field_number(L, fn, e, "rate");
      in.kind = s.kind(field_string(L, fn, e, "kind", "water"));
      in.on = field_boolean(L, fn, e, "on", true);
      d.inflows.push_back(in);
    });
    for_each_entry(L, fn, 2, "outflows", [&](int e, int) {
      const std::string side = lua_type(L, e) == LUA_TSTRING ? lua_tostring(L, e) : "";
      static const char* const sides[] = {"x_min", "x_max", "z_min", "z_max"};
      for (int k = 0; k < 4; ++k)
        if (side == sides[k]) {
          d.outflows.push_back({static_cast<liquid::BodySide>(k)});
          return;
        }
      raise(L, fn, "field 'outflows' lists sides: x_min, x_max, z_min, z_max (got '" + side + "')");
    });
    liquid::World& w = s.ensure_world();
    w.add_body(d);  // checks the rest (regions, levels, rates), naming the body
    push_body(L, s, static_cast<int>(w.body_count()) - 1);
    return 1;  // Stack: +1 (the body)
  });
}

// --- scene:body(name) -> body ----------------------------------------------------------------
int l_body(lua_State* L) {
  const char* fn = "scene:body";
  return bound(L, fn, [&] {
    SceneBinding& s = scene_of(L, fn);
    const std::string name = check_string(L, fn, 2, "name");
    const auto id = s.world ? s.world->find_body(name) : liquid::BodyId{};
    if (!id.valid()) {
      std::string names;
      for (std::size_t i = 0; s.world && i < s.world->body_count(); ++i)
        names += (names.empty() ? "" : ", ") + s.world->body(s.world->body_id(i)).name;
      raise(L, fn, "no body named '" + name + "'; the bodies are: " + (names.empty() ? "(none)" : names));
    }
    push_body(L, s, static_cast<int>(id.index));
    return 1;  // Stack: +1
  });
}

struct Bound {
  SceneBinding& scene;
  liquid::World& world;
  liquid::BodyId id;
};

Bound self(lua_State* L, const char* fn) {
  BodyHandle& b = check_udata<BodyHandle>(L, fn, 1, kBodyType);
  return {*b.scene, *b.scene->world, b.scene->world->body_id(static_cast<std::size_t>(b.index))};
}

/// The body's liquid at (x, z), the method's arguments 2 and 3.
liquid::BodySample sample(lua_State* L, const char* fn, const Bound& b) {
  const double x = check_number(L, fn, 2, "x"), z = check_number(L, fn, 3, "z");
  return b.world.sample_body(b.id, x, z);
}

// body:name() -> string
int l_name(lua_State* L) {
  return bound(L, "body:name", [&] {
    auto b = self(L, "body:name");
    lua_pushstring(L, b.world.body(b.id).name.c_str());
    return 1;  // Stack: +1
  });
}

// body:volume([kind]) -> cc
int l_volume(lua_State* L) {
  const char* fn = "body:volume";
  return bound(L, fn, [&] {
    auto b = self(L, fn);
    const liquid::BodyState st = b.world.body(b.id);
    if (lua_isnoneornil(L, 2)) {
      lua_pushnumber(L, st.volume_cc);
    } else {
      const auto k = b.scene.find_kind(check_string(L, fn, 2, "kind"));
      lua_pushnumber(L, k ? st.volume_by_kind_cc[*k] : 0.0);
    }
    return 1;  // Stack: +1
  });
}

// body:depth(x, z) -> cm (0 outside or dry)
int l_depth(lua_State* L) {
  return bound(L, "body:depth", [&] {
    auto b = self(L, "body:depth");
    lua_pushnumber(L, sample(L, "body:depth", b).depth);
    return 1;  // Stack: +1
  });
}

// body:surface(x, z) -> world y of the surface (cm), or nil outside the body
int l_surface(lua_State* L) {
  return bound(L, "body:surface", [&] {
    auto b = self(L, "body:surface");
    const liquid::BodySample p = sample(L, "body:surface", b);
    if (p.inside) lua_pushnumber(L, p.surface);
    else lua_pushnil(L);
    return 1;  // Stack: +1
  });
}

// body:velocity(x, z) -> u, w (cm/s along x and z; 0, 0 outside or dry)
int l_velocity(lua_State* L) {
  return bound(L, "body:velocity", [&] {
    auto b = self(L, "body:velocity");
    const liquid::BodySample p = sample(L, "body:velocity", b);
    lua_pushnumber(L, p.u);
    lua_pushnumber(L, p.w);
    return 2;  // Stack: +2
  });
}

// body:fractions(x, z) -> {kind = fraction, ...} (the kinds present there; empty where dry)
int l_fractions(lua_State* L) {
  return bound(L, "body:fractions", [&] {
    auto b = self(L, "body:fractions");
    const liquid::BodySample p = sample(L, "body:fractions", b);
    lua_createtable(L, 0, static_cast<int>(p.fractions.size()));  // Stack: +1
    const auto& kinds = b.world.kinds();
    for (std::size_t k = 0; k < p.fractions.size(); ++k)
      if (p.fractions[k] > 0.0) set_field(L, lua_gettop(L), kinds[k].name.c_str(), p.fractions[k]);
    return 1;  // Stack: +1
  });
}

// body:set_inflow(name, rate): a spring's rate (cc/s; 0 stops it)
int l_set_inflow(lua_State* L) {
  const char* fn = "body:set_inflow";
  return bound(L, fn, [&] {
    auto b = self(L, fn);
    const std::string name = check_string(L, fn, 2, "name");
    const double rate = check_number_in(L, fn, 3, "rate", 0, 1e5);
    const auto& def = b.world.body_def(b.id);
    for (std::size_t i = 0; i < def.inflows.size(); ++i)
      if (def.inflows[i].name == name) {
        b.world.set_body_inflow(b.id, i, rate > 0, rate);
        return 0;  // Stack: unchanged
      }
    raise(L, fn, "body '" + def.name + "' has no inflow named '" + name + "'");
  });
}

int l_tostring(lua_State* L) {
  BodyHandle* b = test_udata<BodyHandle>(L, 1, kBodyType);
  if (b && b->scene->world)
    lua_pushfstring(L, "body '%s'", b->scene->world->body(b->scene->world->body_id(static_cast<std::size_t>(b->index))).name.c_str());
  else
    lua_pushstring(L, "body");
  return 1;
}

}  // namespace

int scene_add_body(lua_State* L) { return l_add_body(L); }
int scene_body(lua_State* L) { return l_body(L); }

void register_body_type(lua_State* L) {
  static const luaL_Reg methods[] = {{"name", l_name},         {"volume", l_volume},       {"depth", l_depth},
                                     {"surface", l_surface},   {"velocity", l_velocity},   {"fractions", l_fractions},
                                     {"set_inflow", l_set_inflow}, {nullptr, nullptr}};
  static const luaL_Reg meta[] = {{"__tostring", l_tostring}, {nullptr, nullptr}};
  register_type<BodyHandle>(L, kBodyType, methods, meta);
}

void push_body(lua_State* L, SceneBinding& scene, int index) { push_new<BodyHandle>(L, kBodyType, BodyHandle{&scene, index}); }

}  // namespace pourlab::script
