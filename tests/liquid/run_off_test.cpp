// Every particle ends somewhere: liquid that lands on a vessel's rim or outside runs off and
// lands, drains or spills, and liquid poured below the kill height or under the table top
// counts as drained (the kill height is the only sink below the floor; docs/model.md 3 step 2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/geometry.hpp"
#include "liquid/liquid.hpp"
#include "world_helpers.hpp"

namespace pourlab::liquid {
namespace {

using testing::at;

struct RimCase {
  const char* shape;
  double offset;  // the stream's distance from the axis (cm): on the rim's top
};

class RimStream : public ::testing::TestWithParam<RimCase> {};

// A thin stream onto the flat top of a thick rim. Before the fix the outer meshes were
// open there, the wall test missed, the particle sank into the wall and was put back at
// rest: it stayed "in flight" on the rim for ever.
TEST_P(RimStream, EveryParticleLeavesTheRim) {
  const RimCase c = GetParam();
  for (const bool floor : {true, false}) {
    WorldDef d = testing::audited();
    d.has_floor = floor;
    d.floor_height = 0;
    d.kill_height = -50;
    World w(d);
    VesselDef v;
    v.name = "vessel";
    v.shape = geometry::parse_shape(c.shape);
    v.pose = at(0, -v.shape->lowest_outer({}), 0);
    const VesselId id = w.add_vessel(v);
    double top = -1e9;
    for (const Vec3& p : v.shape->rim()) top = std::max(top, p.y());
    const TapId t = testing::add_tap(w, Vec3(c.offset, v.pose.position.y() + top + 10, 0), 20, 0.1);
    for (int i = 0; i < 120; ++i) w.step();
    w.set_tap(t, false);
    // Off the rim, down the wall and 50 cm to the kill height: well under 2 s.
    int steps = 0;
    for (; steps < 240 && w.particles().size() > 0; ++steps) w.step();
    EXPECT_EQ(w.particles().size(), 0u) << c.shape << " floor " << floor;
    const Ledger l = w.ledger();
    EXPECT_EQ(l.total.in_flight, 0) << c.shape;
    EXPECT_EQ(l.total.in_vessels + (floor ? l.total.spilled : l.total.drained), l.total.emitted) << c.shape;
    EXPECT_EQ(floor ? l.total.drained : l.total.spilled, 0) << c.shape;
    testing::expect_exact_ledger(w);
    (void)id;
  }
}

INSTANTIATE_TEST_SUITE_P(Rims, RimStream,
                         ::testing::Values(RimCase{"cylinder:r=3,h=8,wall=0.5", 3.25},
                                           RimCase{"box:w=6,h=6,d=6,wall=0.5", 3.2},
                                           RimCase{"hemisphere:r=5,wall=0.3", 5.15},
                                           RimCase{"frustum:r0=5,r1=2.5,h=14,wall=0.2", 2.6},
                                           RimCase{"frustum:r0=5,r1=2.5,h=14,wall=0.2", 2.5}));

/// A cup holding 100 cc is lowered to y = -30 (its top 26 cm below `where`), tilted past 90
/// degrees and held: everything it held leaves it. Returns the ledger.
Ledger pour_low(double kill, bool floor, double floor_y) {
  WorldDef d = testing::audited();
  d.kill_height = kill;
  d.has_floor = floor;
  d.floor_height = floor_y;
  World w(d);
  const VesselId id = testing::add_vessel(w, "cylinder:r=3,h=8", at(0, 20, 0), "cup", {100});
  for (int i = 1; i <= 120; ++i) {
    w.set_pose(id, at(0, 20 - 50.0 * i / 120, 0));
    w.step();
  }
  for (int i = 1; i <= 120; ++i) {
    w.set_pose(id, at(0, -30, 0, M_PI * 0.75 * i / 120));
    w.step();
  }
  for (int i = 0; i < 240; ++i) w.step();
  EXPECT_EQ(w.particles().size(), 0u);
  testing::expect_exact_ledger(w);
  return w.ledger();
}

TEST(KillHeight, AVesselBelowItPoursIntoDrainedNotSpilled) {
  const Quanta all = to_quanta(100);
  for (const bool floor : {false, true}) {
    const Ledger l = pour_low(0, floor, 0);  // the cup at -30 is below both
    EXPECT_EQ(l.total.in_vessels, 0);
    EXPECT_EQ(l.total.drained, all) << "floor " << floor;
    EXPECT_EQ(l.total.spilled, 0) << "floor " << floor;
  }
}

TEST(KillHeight, LiquidPouredUnderTheFloorFallsToTheKillHeight) {
  // Floor at 0, kill height at -100, the cup held at -30 under the table top: its liquid
  // never lands on the floor (it starts below it), so it drains.
  const Ledger l = pour_low(-100, true, 0);
  EXPECT_EQ(l.total.drained, to_quanta(100));
  EXPECT_EQ(l.total.spilled, 0);
}

TEST(KillHeight, PouredAboveTheFloorStillSpills) {
  // The same pour with the floor 20 cm under the cup: it lands there.
  const Ledger l = pour_low(-100, true, -50);
  EXPECT_EQ(l.total.spilled, to_quanta(100));
  EXPECT_EQ(l.total.drained, 0);
}

}  // namespace
}  // namespace pourlab::liquid
