// `vessel` values of a task script: queries of one vessel (volume per kind, level, tilt,
// position, velocity, ...) and its marks. Degrees and cm/cc here; radians in the world.
#include <cmath>
#include <vector>
#include <lua.hpp>

#include "core/utf8.hpp"
#include "script/lua_checks.hpp"
#include "script/lua_userdata.hpp"
#include "script/wrap_scene.hpp"

namespace pourlab::script {
namespace {

struct Bound {
  SceneBinding& scene;
  liquid::World& world;
  liquid::VesselId id;
};

/// The vessel at argument 1 and its world. Queries work from the vessel's creation on.
Bound self(lua_State* L, const char* fn) {
  VesselHandle& v = check_udata<VesselHandle>(L, fn, 1, kVesselType);
  return {*v.scene, *v.scene->world, v.scene->vessel_id(v.index)};
}

void push_vec3(lua_State* L, const liquid::Vec3& v) {
  lua_pushnumber(L, v.x());
  lua_pushnumber(L, v.y());
  lua_pushnumber(L, v.z());
}

// vessel:name() -> string
int l_name(lua_State* L) {
  return bound(L, "vessel:name", [&] {
    auto b = self(L, "vessel:name");
    lua_pushstring(L, b.world.vessel(b.id).name.c_str());
    return 1;  // Stack: +1
  });
}

// vessel:volume([kind]) -> cc (all kinds, or one kind by name; 0 for a kind it never held)
int l_volume(lua_State* L) {
  const char* fn = "vessel:volume";
  return bound(L, fn, [&] {
    auto b = self(L, fn);
    if (lua_isnoneornil(L, 2)) {
      lua_pushnumber(L, b.world.vessel(b.id).volume_cc);
      return 1;  // Stack: +1
    }
    const std::string name = check_string(L, fn, 2, "kind");
    const auto k = b.scene.find_kind(name);
    if (!k) raise(L, fn, "argument 2 'kind': no liquid kind '" + name + "' in this scene");
    lua_pushnumber(L, liquid::to_cc(b.world.vessel_quanta(b.id, *k)));
    return 1;  // Stack: +1
  });
}

// vessel:kinds() -> {kind = cc, ...} of the kinds it holds now
int l_kinds(lua_State* L) {
  const char* fn = "vessel:kinds";
  return bound(L, fn, [&] {
    auto b = self(L, fn);
    const auto& kinds = b.world.kinds();
    lua_createtable(L, 0, static_cast<int>(kinds.size()));
    for (std::size_t k = 0; k < kinds.size(); ++k) {
      const auto q = b.world.vessel_quanta(b.id, static_cast<liquid::KindId>(k));
      if (q > 0) set_field(L, lua_gettop(L), kinds[k].name.c_str(), liquid::to_cc(q));
    }
    return 1;  // Stack: +1
  });
}

// vessel:level() -> H (cm above the vessel's centre C, may be negative)
int l_level(lua_State* L) {
  return bound(L, "vessel:level", [&] {
    auto b = self(L, "vessel:level");
    lua_pushnumber(L, b.world.vessel(b.id).level);
    return 1;  // Stack: +1
  });
}

// vessel:depth() -> cm of liquid above the cavity's lowest point (0 when empty)
int l_depth(lua_State* L) {
  return bound(L, "vessel:depth", [&] {
    auto b = self(L, "vessel:depth");
    const auto st = b.world.vessel(b.id);
    const double lowest = b.world.shape(b.id).lowest(st.pose.orientation);
    lua_pushnumber(L, st.volume_cc > 0 ? std::max(0.0, st.level - lowest) : 0.0);
    return 1;  // Stack: +1
  });
}

// vessel:capacity() -> cc it holds at its present tilt
int l_capacity(lua_State* L) {
  return bound(L, "vessel:capacity", [&] {
    auto b = self(L, "vessel:capacity");
    lua_pushnumber(L, b.world.vessel(b.id).capacity_cc);
    return 1;  // Stack: +1
  });
}

// vessel:tilt() -> degrees between its up axis and world up (0 upright)
int l_tilt(lua_State* L) {
  return bound(L, "vessel:tilt", [&] {
    auto b = self(L, "vessel:tilt");
    lua_pushnumber(L, geometry::tilt_angle(b.world.vessel(b.id).pose.orientation) / kDegree);
    return 1;  // Stack: +1
  });
}

// vessel:orientation() -> theta, phi, psi (degrees)
int l_orientation(lua_State* L) {
  return bound(L, "vessel:orientation", [&] {
    auto b = self(L, "vessel:orientation");
    const auto o = b.world.vessel(b.id).pose.orientation;
    lua_pushnumber(L, o.theta / kDegree);
    lua_pushnumber(L, o.phi / kDegree);
    lua_pushnumber(L, o.psi / kDegree);
    return 3;  // Stack: +3
  });
}

// vessel:position() -> x, y, z (cm, its centre C)
int l_position(lua_State* L) {
  return bound(L, "vessel:position", [&] {
    auto b = self(L, "vessel:position");
    push_vec3(L, b.world.vessel(b.id).pose.position);
    return 3;  // Stack: +3
  });
}

// vessel:velocity() -> vx, vy, vz (cm/s)
int l_velocity(lua_State* L) {
  return bound(L, "vessel:velocity", [&] {
    auto b = self(L, "vessel:velocity");
    push_vec3(L, b.world.vessel(b.id).velocity);
    return 3;  // Stack: +3
  });
}

// vessel:pour_point() -> x, y, z (cm, world): where it pours from now
int l_pour_point(lua_State* L) {
  return bound(L, "vessel:pour_point", [&] {
    auto b = self(L, "vessel:pour_point");
    push_vec3(L, b.world.vessel(b.id).pour_point);
    return 3;  // Stack: +3
  });
}

// vessel:caught([kind]) / vessel:poured([kind]) -> cc over the session: caught from falling
// liquid, poured out over its rim; of one kind when a kind is named
int flow(lua_State* L, const char* fn, liquid::Quanta liquid::VesselFlow::*total,
         std::vector<liquid::Quanta> liquid::VesselFlow::*by_kind) {
  return bound(L, fn, [&] {
    auto b = self(L, fn);
    const liquid::VesselFlow f = b.world.ledger().vessels.at(b.id.index);
    if (lua_isnoneornil(L, 2)) {
      lua_pushnumber(L, liquid::to_cc(f.*total));
      return 1;  // Stack: +1
    }
    const std::string name = check_string(L, fn, 2, "kind");
    const auto k = b.scene.find_kind(name);
    if (!k) raise(L, fn, "argument 2 'kind': no liquid kind '" + name + "' in this scene");
    lua_pushnumber(L, liquid::to_cc((f.*by_kind).at(*k)));
    return 1;  // Stack: +1
  });
}

int l_caught(lua_State* L) {
  return flow(L, "vessel:caught", &liquid::VesselFlow::caught, &liquid::VesselFlow::caught_by_kind);
}

int l_poured(lua_State* L) {
  return flow(L, "vessel:poured", &liquid::VesselFlow::poured_out, &liquid::VesselFlow::poured_out_by_kind);
}

// vessel:is_held() / vessel:is_dipped() -> boolean
int l_is_held(lua_State* L) {
  return bound(L, "vessel:is_held", [&] {
    VesselHandle& v = check_udata<VesselHandle>(L, "vessel:is_held", 1, kVesselType);
    lua_pushboolean(L, v.scene->held == v.index);
    return 1;  // Stack: +1
  });
}

int l_is_dipped(lua_State* L) {
  return bound(L, "vessel:is_dipped", [&] {
    auto b = self(L, "vessel:is_dipped");
    lua_pushboolean(L, b.world.vessel(b.id).dipped);
    return 1;  // Stack: +1
  });
}

// vessel:add_mark(volume_cc [, label]): a line on its wall at the level that holds
// volume_cc upright
int l_add_mark(lua_State* L) {
  const char* fn = "vessel:add_mark";
  return bound(L, fn, [&] {
    auto b = self(L, fn);
    const double cap = b.world.shape(b.id).capacity(geometry::Orientation{});
    const double volume = check_number_in(L, fn, 2, "volume", 0, cap);
    std::string label = opt_string(L, fn, 3, "label", "");
    label.resize(whole_characters_within(label, 60));  // never half a character
    b.scene.marks.push_back({static_cast<int>(b.id.index), volume, std::move(label)});
    return 0;  // Stack: unchanged
  });
}

// vessel:move_to({x =, y =, z = (cm), theta =, phi =, psi = (degrees)}, seconds): moves a
// vessel that is not held there, eased, over `seconds` of simulation time from the next step
// (a field left out keeps the vessel's value). The session sets the pose each step, so the
// motion is swept like the held vessel's; a new move_to replaces one under way.
int l_move_to(lua_State* L) {
  const char* fn = "vessel:move_to";
  return bound(L, fn, [&] {
    auto b = self(L, fn);
    VesselHandle& v = check_udata<VesselHandle>(L, fn, 1, kVesselType);
    check_table(L, fn, 2, "pose");
    check_fields(L, fn, 2, {"x", "y", "z", "theta", "phi", "psi"});
    const double seconds = check_number_in(L, fn, 3, "seconds", 0, kMaxTimeLimitSeconds);
    if (!(seconds > 0)) raise(L, fn, "argument 3 'seconds' must be more than 0 (a move takes time)");
    if (b.scene.held == v.index)
      raise(L, fn, "'" + b.world.vessel(b.id).name + "' is held: the trainee's hand moves it (scene:hold another first)");
    const geometry::Pose now = b.world.vessel(b.id).pose;
    geometry::Pose to = now;
    to.position.x() = field_number(L, fn, 2, "x", now.position.x());
    to.position.y() = field_number(L, fn, 2, "y", now.position.y());
    to.position.z() = field_number(L, fn, 2, "z", now.position.z());
    for (int i = 0; i < 3; ++i)
      if (!(std::abs(to.position[i]) <= kMaxMoveCm))
        raise(L, fn, "the pose's position must lie within " + std::to_string(static_cast<int>(kMaxMoveCm)) +
                         " cm of the origin on each axis");
    to.orientation.theta = field_number(L, fn, 2, "theta", now.orientation.theta / kDegree) * kDegree;
    to.orientation.phi = field_number(L, fn, 2, "phi", now.orientation.phi / kDegree) * kDegree;
    to.orientation.psi = field_number(L, fn, 2, "psi", now.orientation.psi / kDegree) * kDegree;
    for (double a : {to.orientation.theta, to.orientation.phi, to.orientation.psi})
      if (!(std::abs(a) <= 4 * kPi)) raise(L, fn, "the pose's angles must lie within 720 degrees");
    std::erase_if(b.scene.moves, [&](const VesselMove& m) { return m.vessel == v.index; });
    b.scene.moves.push_back({v.index, now, to, b.world.time(), seconds});
    return 0;  // Stack: unchanged
  });
}

// vessel:is_moving() -> true while a move_to is under way
int l_is_moving(lua_State* L) {
  const char* fn = "vessel:is_moving";
  return bound(L, fn, [&] {
    auto b = self(L, fn);
    VesselHandle& v = check_udata<VesselHandle>(L, fn, 1, kVesselType);
    bool moving = false;
    for (const auto& m : b.scene.moves) moving = moving || m.vessel == v.index;
    lua_pushboolean(L, moving);
    return 1;  // Stack: +1
  });
}

int l_tostring(lua_State* L) {
  VesselHandle* v = test_udata<VesselHandle>(L, 1, kVesselType);
  if (v && v->scene->world)
    lua_pushfstring(L, "vessel '%s'", v->scene->world->vessel(v->scene->vessel_id(v->index)).name.c_str());
  else
    lua_pushstring(L, "vessel");
  return 1;
}

int l_eq(lua_State* L) {
  VesselHandle* a = test_udata<VesselHandle>(L, 1, kVesselType);
  VesselHandle* b = test_udata<VesselHandle>(L, 2, kVesselType);
  lua_pushboolean(L, a && b && a->scene == b->scene && a->index == b->index);
  return 1;
}

}  // namespace

void register_vessel_type(lua_State* L) {
  static const luaL_Reg methods[] = {
      {"name", l_name},         {"volume", l_volume},       {"kinds", l_kinds},
      {"level", l_level},       {"depth", l_depth},         {"capacity", l_capacity},
      {"tilt", l_tilt},         {"orientation", l_orientation}, {"position", l_position},
      {"velocity", l_velocity}, {"pour_point", l_pour_point}, {"caught", l_caught},
      {"poured", l_poured},     {"is_held", l_is_held},     {"is_dipped", l_is_dipped},
      {"add_mark", l_add_mark}, {"move_to", l_move_to},     {"is_moving", l_is_moving},
      {nullptr, nullptr}};
  static const luaL_Reg meta[] = {{"__tostring", l_tostring}, {"__eq", l_eq}, {nullptr, nullptr}};
  register_type<VesselHandle>(L, kVesselType, methods, meta);
}

void push_vessel(lua_State* L, SceneBinding& scene, int index) {
  push_new<VesselHandle>(L, kVesselType, VesselHandle{&scene, index});
}

}  // namespace pourlab::script
