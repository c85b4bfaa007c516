// The ledger: emitted = in vessels + in flight + drained + spilled, exactly, per kind, with
// fractional particles carried.
#include <gtest/gtest.h>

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
  VesselDef cup;
  cup.name = "cup";
  cup.shape = test_box(10, 10, 10);
  cup.pose = at(0, 5, 0);
  const VesselId id = w.add_vessel(cup);
  TapDef tap;
  tap.position = Vec3(0, 30, 0);
  tap.radius = 2;
  tap.rate_cc_s = 24;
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
  VesselDef cup;
  cup.shape = test_box(10, 10, 10);
  cup.pose = at(0, 5, 0);
  cup.contents_cc = {123.456789};
  w.add_vessel(cup);
  TapDef tap;
  tap.rate_cc_s = 7.77;
  tap.position = Vec3(0, 20, 0);
  w.add_tap(tap);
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
  VesselDef cup;
  cup.shape = test_box(6, 6, 6);
  cup.pose = at(0, 3, 0);
  cup.pour = PourModel::weir;
  w.add_vessel(cup);
  TapDef tap;
  tap.rate_cc_s = 50;
  tap.position = Vec3(0, 20, 0);
  w.add_tap(tap);
  for (int i = 0; i < 20000; ++i) w.step();
  const Ledger l = w.ledger();
  EXPECT_EQ(l.total.error(), 0);
  EXPECT_EQ(l.total.relative_error(), 0.0);
  EXPECT_GT(l.vessels[0].poured_out, 0);
}

}  // namespace
}  // namespace pourlab::liquid
