// The ledger: emitted = in vessels + in flight + drained + spilled, exactly, per kind, with
// fractional particles carried.
#include <gtest/gtest.h>

#include "geometry/geometry.hpp"
#include "liquid/liquid.hpp"
#include "test_box.hpp"
#include "world_helpers.hpp"

namespace pourlab::liquid {
namespace {

using testing::at;
using testing::test_box;

TEST(Ledger, TapIntoBoxIsExactAndCountsCatchAndSpill) {
  WorldDef d = testing::audited();
  d.has_floor = true;
  d.floor_height = 0;
  World w(d);
  const VesselId id = testing::add_vessel(w, test_box(10, 10, 10), at(0, 5, 0), "cup");
  const TapDef tap = testing::tap_def(Vec3(0, 30, 0), 24, 2);
  w.add_tap(tap);
  TapDef off_target = tap;
  off_target.name = "beside";
  off_target.position = Vec3(30, 30, 0);
  w.add_tap(off_target);
  for (int i = 0; i < 240; ++i) w.step();
  const Ledger l = w.ledger();
  EXPECT_EQ(l.total.error(), 0);
  EXPECT_GT(l.total.spilled, 0);
  EXPECT_GT(l.total.in_vessels, 0);
  EXPECT_EQ(l.total.in_vessels, l.vessels[id.index].caught);
  EXPECT_NEAR(w.vessel(id).volume_cc, to_cc(l.total.in_vessels), 1e-12);
  // 2 s at 24 cc/s per tap, minus what is still in flight or carried in the taps.
  EXPECT_NEAR(to_cc(l.total.emitted), 96.0, 0.2);
}

TEST(Ledger, FractionalParticlesAreCarriedNotRounded) {
  // 0.3 cc/s at N = 10 and 120 steps/s is 0.025 particles per step: with rounding per step
  // nothing would ever come out. Carried, exactly 3 particles leave per second.
  World w(testing::audited());
  TapDef tap;
  tap.rate_cc_s = 0.3;
  const TapId t = w.add_tap(tap);
  for (int i = 0; i < 1200; ++i) w.step();
  const Ledger l = w.ledger();
  EXPECT_EQ(l.total.emitted, 30 * w.quanta_per_particle());
  EXPECT_EQ(l.total.error(), 0);
  w.set_tap(t, false);
  for (int i = 0; i < 120; ++i) w.step();
  EXPECT_EQ(w.ledger().total.emitted, 30 * w.quanta_per_particle());
}

TEST(Ledger, NonIntegerParticlesPerCcStillBalances) {
  WorldDef d = testing::audited();
  d.particles_per_cc = 3.0;  // 333333333 quanta per particle, not a divisor of 1 cc
  World w(d);
  testing::add_vessel(w, test_box(10, 10, 10), at(0, 5, 0), VesselDef{}.name, {123.456789});
  testing::add_tap(w, Vec3(0, 20, 0), 7.77);
  for (int i = 0; i < 600; ++i) w.step();
  testing::expect_exact_ledger(w);
  EXPECT_EQ(w.ledger().total.initial, to_quanta(123.456789));
}

TEST(Ledger, KillHeightDrains) {
  WorldDef d = testing::audited();
  d.kill_height = -10;
  World w(d);
  w.emit_particle(Vec3(0, 0, 0), Vec3(0, 0, 0));
  for (int i = 0; i < 120; ++i) w.step();
  const Ledger l = w.ledger();
  EXPECT_EQ(l.total.drained, w.quanta_per_particle());
  EXPECT_EQ(l.total.in_flight, 0);
  const auto events = w.take_events();
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back().type, EventType::drained);
}

TEST(Ledger, RelativeErrorIsZeroOverManySteps) {
  // A long run with catching, pouring (initial contents over capacity) and spilling.
  WorldDef d = default_world_def();
  d.has_floor = true;
  World w(d);
  VesselDef cup = testing::vessel_def(test_box(6, 6, 6), at(0, 3, 0));
  cup.pour = PourModel::weir;
  w.add_vessel(cup);
  testing::add_tap(w, Vec3(0, 20, 0), 50);
  for (int i = 0; i < 20000; ++i) w.step();
  const Ledger l = w.ledger();
  EXPECT_EQ(l.total.error(), 0);
  EXPECT_EQ(l.total.relative_error(), 0.0);
  EXPECT_GT(l.vessels[0].poured_out, 0);
}

TEST(Ledger, PerKindVesselFlowsAreExactAndSumToTheTotals) {
  // Two kinds: a pot holds water and syrup; a cup under two taps (one of each) catches,
  // fills and pours its mixture over the rim; a second cup dipped into the pot takes its
  // inflow in the pot's proportions. Every vessel's contents of every kind is its initial
  // amount plus what it caught and took in minus what it poured and gave away, exactly.
  WorldDef d = testing::audited();
  d.kinds.push_back(LiquidKind{"syrup", {0.8f, 0.5f, 0.1f}});
  d.has_floor = true;
  d.floor_height = -1;
  World w(d);
  // The pot's 4000 cc stand 12.7 cm deep.
  const VesselId pot_id = testing::add_vessel(w, "cylinder:r=10,h=20", at(40, 10, 0), "pot", {3000, 1000});
  const VesselId cup_id = testing::add_vessel(w, "cylinder:r=3,h=6", at(0, 3, 0), "cup");
  const VesselId dip_id = testing::add_vessel(w, "cylinder:r=3,h=8", at(40, 40, 0), "dipper");
  const TapDef water = testing::tap_def(Vec3(0, 20, 0), 120, 1);
  w.add_tap(water);
  TapDef syrup = water;
  syrup.name = "syrup";
  syrup.kind = 1;
  syrup.rate_cc_s = 40;
  w.add_tap(syrup);
  for (int i = 0; i < 240; ++i) {
    if (i == 120) w.set_pose(dip_id, at(40, 6, 0));  // its rim (y = 10) under the surface
    w.step();
  }
  const Ledger l = w.ledger();
  for (const VesselId id : {pot_id, cup_id, dip_id}) {
    const VesselFlow& f = l.vessels[id.index];
    ASSERT_EQ(f.caught_by_kind.size(), 2u);
    ASSERT_EQ(f.poured_out_by_kind.size(), 2u);
    ASSERT_EQ(f.inflow_by_kind.size(), 2u);
    EXPECT_EQ(f.caught, f.caught_by_kind[0] + f.caught_by_kind[1]);
    EXPECT_EQ(f.poured_out, f.poured_out_by_kind[0] + f.poured_out_by_kind[1]);
    EXPECT_EQ(f.inflow, f.inflow_by_kind[0] + f.inflow_by_kind[1]);
  }
  const VesselFlow& c = l.vessels[cup_id.index];
  const VesselFlow& p = l.vessels[pot_id.index];
  const VesselFlow& s = l.vessels[dip_id.index];
  EXPECT_GT(c.caught_by_kind[0], 0);
  EXPECT_GT(c.caught_by_kind[1], 0);
  EXPECT_GT(c.poured_out_by_kind[0], 0);  // full: the mixture pours over the rim
  EXPECT_GT(c.poured_out_by_kind[1], 0);
  EXPECT_GT(s.inflow_by_kind[0], 0);
  EXPECT_GT(s.inflow_by_kind[1], 0);
  const Quanta initial_pot[2] = {to_quanta(3000), to_quanta(1000)};
  for (KindId k = 0; k < 2; ++k) {
    EXPECT_EQ(w.vessel_quanta(cup_id, k), c.caught_by_kind[k] + c.inflow_by_kind[k] - c.poured_out_by_kind[k]) << int(k);
    EXPECT_EQ(w.vessel_quanta(dip_id, k), s.caught_by_kind[k] + s.inflow_by_kind[k] - s.poured_out_by_kind[k]) << int(k);
    // The pot gave the dipper its inflow.
    EXPECT_EQ(w.vessel_quanta(pot_id, k), initial_pot[k] + p.caught_by_kind[k] + p.inflow_by_kind[k] -
                                              p.poured_out_by_kind[k] - s.inflow_by_kind[k]) << int(k);
  }
  // In the pot's proportions (3:1), to within one quantum per kind.
  EXPECT_NEAR(static_cast<double>(s.inflow_by_kind[0]), 3.0 * static_cast<double>(s.inflow_by_kind[1]), 4.0);
  testing::expect_exact_ledger(w);
}

}  // namespace
}  // namespace pourlab::liquid
