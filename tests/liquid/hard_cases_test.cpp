// The remaining hard cases: a frame hitch, a million particles, bad definitions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geometry/geometry.hpp"
#include "liquid/liquid.hpp"
#include "world_helpers.hpp"

namespace pourlab::liquid {
namespace {

using testing::at;

TEST(HardCases, HalfSecondHitchTakesTheCappedStepsAndLosesNothing) {
  WorldDef d = testing::audited();
  d.max_catch_up_steps = 8;
  World w(d);
  const VesselId id = testing::add_vessel(w, "cylinder:r=4,h=10", at(0, 5, 0), "cup");
  testing::add_tap(w, Vec3(0, 30, 0), 40);
  for (int i = 0; i < 60; ++i) EXPECT_EQ(w.advance(1.0 / 60.0), 2);
  // The hand jumps 20 cm during the hitch: the steps interpolate the way there.
  w.set_pose(id, at(20, 5, 0));
  const double before = w.time();
  EXPECT_EQ(w.advance(0.5), 8);
  EXPECT_NEAR(w.time() - before, 8 * d.dt, 1e-12);
  EXPECT_NEAR(w.vessel(id).pose.position.x(), 20.0, 1e-12);
  EXPECT_NEAR(w.vessel(id).velocity.x(), 20.0 / 8 / d.dt, 1e-6);  // not 20 cm in one step
  EXPECT_EQ(w.advance(1.0 / 60.0), 2);  // and no debt afterwards
  testing::expect_exact_ledger(w);
}

TEST(HardCases, AdvanceSplitsFramesIntoFixedSteps) {
  World w;
  int steps = 0;
  for (int i = 0; i < 100; ++i) steps += w.advance(1.0 / 144.0);  // 144 Hz display
  EXPECT_EQ(steps, static_cast<int>(std::floor(100.0 / 144.0 * 120.0 + 1e-9)));
  EXPECT_THROW(w.advance(std::nan("")), LiquidError);
  EXPECT_THROW(w.advance(-1.0), LiquidError);
}

TEST(HardCases, AMillionParticlesInFlight) {
  WorldDef d = default_world_def();
  d.kill_height = -1e6;
  World w(d);
  testing::add_vessel(w, "cylinder:r=4,h=10", at(0, 5, 0));
  for (int i = 0; i < 1000; ++i)
    for (int k = 0; k < 1000; ++k) w.emit_particle(Vec3(0.1 * i - 50, 100 + 0.01 * k, 0.1 * k - 50), Vec3(0, 0, 0));
  ASSERT_EQ(w.particles().size(), 1000000u);
  for (int s = 0; s < 30; ++s) w.step();
  testing::expect_exact_ledger(w);
  EXPECT_GT(w.ledger().total.in_flight, 0);
}

TEST(HardCases, BadDefinitionsAreRejectedWithAMessage) {
  WorldDef d;
  d.dt = 0;
  EXPECT_THROW(World{d}, LiquidError);
  d = WorldDef{};
  d.particles_per_cc = std::nan("");
  EXPECT_THROW(World{d}, LiquidError);
  d = WorldDef{};
  d.kinds.clear();
  EXPECT_THROW(World{d}, LiquidError);
  World w;
  VesselDef v;
  EXPECT_THROW(w.add_vessel(v), LiquidError);  // no shape
  v.shape = geometry::parse_shape("cylinder:r=4,h=10");
  v.contents_cc = {-1};
  EXPECT_THROW(w.add_vessel(v), LiquidError);
  v.contents_cc = {1, 2};  // two kinds, the world has one
  EXPECT_THROW(w.add_vessel(v), LiquidError);
  v.contents_cc = {};
  const VesselId id = w.add_vessel(v);
  EXPECT_THROW(w.add_vessel(v), LiquidError);  // same name
  Pose bad;
  bad.position.x() = std::nan("");
  EXPECT_THROW(w.set_pose(id, bad), LiquidError);
  EXPECT_THROW(w.vessel(VesselId{}), LiquidError);
  EXPECT_THROW(w.vessel(VesselId{5}), LiquidError);
  TapDef t;
  t.direction = Vec3::Zero();
  EXPECT_THROW(w.add_tap(t), LiquidError);
  t = TapDef{};
  t.kind = 3;
  EXPECT_THROW(w.add_tap(t), LiquidError);
  EXPECT_THROW(parse_pour_model("drip"), LiquidError);
  try {
    parse_pour_model("drip");
  } catch (const LiquidError& e) {
    EXPECT_NE(std::string(e.what()).find("instant, weir"), std::string::npos);
  }
}

TEST(HardCases, StageObserverSeesEveryStageInOrder) {
  struct Recorder : StageObserver {
    std::vector<std::string> seen;
    void begin(Stage s) override { seen.push_back(std::string("+") + stage_name(s)); }
    void end(Stage s) override { seen.push_back(std::string("-") + stage_name(s)); }
  } rec;
  World w;
  w.step(&rec);
  const std::vector<std::string> want = {"+move", "-move", "+catch", "-catch", "+dip", "-dip",
                                         "+overflow", "-overflow", "+taps", "-taps"};
  EXPECT_EQ(rec.seen, want);
}

TEST(HardCases, ACupNearlyAsWideAsThePotDipsFillsAndLiftsOut) {
  // In the world, not just the solver: a wall-less cup of radius 9.99 lowered into a pot of
  // radius 10 holding 1000 cc (3.2 cm deep), where the paper's iteration (21) would crawl at
  // the rate 0.998 a step. The displaced liquid climbs far above the cup's rim (C + 4 = 10
  // at C = 6), so it flows in (12)-(15) until the pot's surface is down at the rim: the pot
  // keeps what fits below y = 10 around the cup's body, pi 10^2 10 - pi 9.99^2 8 cc, the cup
  // takes the rest and keeps it when lifted out. Nothing is lost, nothing is NaN, and every
  // step's solve stays bounded.
  World w(testing::audited());
  const VesselId pot_id = testing::add_vessel(w, "cylinder:r=10,h=20", at(0, 10, 0), "pot", {1000});
  const VesselId cup_id = testing::add_vessel(w, "cylinder:r=9.99,h=8", at(0, 30, 0), "cup");
  int most = 0;
  for (int i = 1; i <= 240; ++i) {
    const double y = i <= 120 ? 30.0 - 24.0 * i / 120 : 6.0 + 24.0 * (i - 120) / 120;  // down to C = 6, up again
    w.set_pose(cup_id, at(0, y, 0));
    w.step();
    most = std::max(most, w.last_step_stats().dip_solver_evaluations);
    ASSERT_TRUE(std::isfinite(w.vessel(pot_id).level)) << i;
  }
  const double kept = M_PI * 100.0 * 10.0 - M_PI * 9.99 * 9.99 * 8.0;
  EXPECT_NEAR(w.vessel(cup_id).volume_cc, 1000.0 - kept, 1e-3);
  EXPECT_NEAR(w.vessel(pot_id).volume_cc, kept, 1e-3);
  EXPECT_LT(most, 1000);
  for (int i = 0; i < 120; ++i) w.step();
  EXPECT_EQ(w.particles().size(), 0u);
  testing::expect_exact_ledger(w);
}

}  // namespace
}  // namespace pourlab::liquid
