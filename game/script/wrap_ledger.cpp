// The ledger as a task script sees it: a table of cc, recounted by the world from its
// particles and vessels (liquid.hpp: exact, in quanta). caught and poured are summed over
// the vessels' flows, per kind when a kind is asked for.
#include <lua.hpp>

#include "script/lua_checks.hpp"
#include "script/wrap_scene.hpp"

namespace pourlab::script {

void push_ledger(lua_State* L, const SceneBinding& scene, std::optional<liquid::KindId> kind) {
  const liquid::Ledger led = scene.world->ledger();
  const liquid::LedgerAccount& a = kind ? led.kinds.at(*kind) : led.total;
  liquid::Quanta caught = 0, poured = 0;
  for (const auto& f : led.vessels) {
    caught += kind ? f.caught_by_kind.at(*kind) : f.caught;
    poured += kind ? f.poured_out_by_kind.at(*kind) : f.poured_out;
  }
  lua_createtable(L, 0, 9);
  const int t = lua_gettop(L);
  set_field(L, t, "initial", liquid::to_cc(a.initial));
  set_field(L, t, "emitted", liquid::to_cc(a.emitted));
  set_field(L, t, "in_vessels", liquid::to_cc(a.in_vessels));
  set_field(L, t, "in_flight", liquid::to_cc(a.in_flight));
  set_field(L, t, "drained", liquid::to_cc(a.drained));
  set_field(L, t, "spilled", liquid::to_cc(a.spilled));
  set_field(L, t, "error", liquid::to_cc(a.error()));
  set_field(L, t, "caught", liquid::to_cc(caught));
  set_field(L, t, "poured", liquid::to_cc(poured));
  // A scene with a flowing body (docs/flow.md) has its column; one without, the table as
  // before issue 19.
  if (!led.bodies.empty()) set_field(L, t, "in_bodies", liquid::to_cc(a.in_bodies));
  // Stack: +1 (the ledger table)
}

}  // namespace pourlab::script
