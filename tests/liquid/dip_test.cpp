// Dipping, inflow and skimming in the world (8)-(16), with the real shapes.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/geometry.hpp"
#include "liquid/liquid.hpp"
#include "world_helpers.hpp"

namespace pourlab::liquid {
namespace {

using testing::at;

struct PotAndCup {
  World world{testing::audited()};
  VesselId pot, cup;
};

/// A cylinder pot r = 10, h = 20 (bottom at y = 0) holding `volume`, and a wall-less
/// cylinder cup r = 3, h = 8 held at `y` (its C) above the pot's centre.
PotAndCup pot_and_cup(double volume, double y) {
  PotAndCup s;
  s.pot = testing::add_vessel(s.world, "cylinder:r=10,h=20", at(0, 10, 0), "pot", {volume});
  VesselDef cup = testing::vessel_def("cylinder:r=3,h=8", at(0, y, 0), "cup");
  cup.held = true;
  s.cup = s.world.add_vessel(cup);
  return s;
}

double area(double r) { return M_PI * r * r; }

TEST(Dip, LoweredCupRaisesThePotByWhatItDisplaces) {
  const double V = area(10) * 8;  // depth 8
  PotAndCup s = pot_and_cup(V, 30);
  s.world.step();
  EXPECT_FALSE(s.world.vessel(s.cup).dipped);
  // Cup bottom at y = 4 (C at 8): 4 cm under the undisturbed surface, rim at 12 above it.
  s.world.set_pose(s.cup, at(0, 8, 0));
  s.world.step();
  const VesselState pot = s.world.vessel(s.pot);
  const VesselState cup = s.world.vessel(s.cup);
  // Surface depth d: A d = V + a (d - 4).
  const double d = (V - area(3) * 4) / (area(10) - area(3));
  EXPECT_NEAR(pot.level + 10.0, d, 1e-6);
  EXPECT_TRUE(cup.dipped);
  EXPECT_EQ(cup.dipped_into, s.pot);
  EXPECT_FALSE(cup.submerged);
  EXPECT_EQ(cup.volume_cc, 0.0);  // surface below its rim: displacement only
  EXPECT_NEAR(pot.displaced_cc, area(3) * (d - 4), 1e-4);
  bool dipped_event = false;
  for (const Event& e : s.world.take_events()) dipped_event |= e.type == EventType::dipped;
  EXPECT_TRUE(dipped_event);
  testing::expect_exact_ledger(s.world);
}

TEST(Dip, SubmergedThenLiftedSkimsAFullCup) {
  const double V = area(10) * 15;  // depth 15
  PotAndCup s = pot_and_cup(V, 30);
  s.world.step();
  s.world.set_pose(s.cup, at(0, 6, 0));  // cup from y = 2 to 10: well under the surface
  s.world.step();
  VesselState cup = s.world.vessel(s.cup);
  EXPECT_TRUE(cup.submerged);
  EXPECT_NEAR(cup.volume_cc, area(3) * 8, 1e-3);
  // (16): the pot keeps V - Vm1 and the cup's whole body displaces Vm1+ = Vm1 (no wall), so
  // the surface is back where it was: A d = (V - a 8) + a 8.
  EXPECT_NEAR(s.world.vessel(s.pot).level + 10.0, V / area(10), 1e-6);
  for (int i = 1; i <= 60; ++i) {
    s.world.set_pose(s.cup, at(0, 6 + 0.5 * i, 0));
    s.world.step();
  }
  cup = s.world.vessel(s.cup);
  EXPECT_FALSE(cup.dipped);
  EXPECT_NEAR(cup.volume_cc, area(3) * 8, 1e-3);  // kept what it took
  EXPECT_NEAR(s.world.vessel(s.pot).volume_cc, V - area(3) * 8, 1e-3);
  testing::expect_exact_ledger(s.world);
}

TEST(Dip, InflowStopsWhenTheLevelsMeetAtThePourPoint) {
  // (12)-(14): little liquid above the cup's rim: it flows in until the pot's surface is at
  // the rim, and the cup is not full.
  const double V = area(10) * 8;
  PotAndCup s = pot_and_cup(V, 30);
  s.world.step();
  // Cup from y = 3 to 11 with the rim at 7.5 under... choose C = 3.5: rim at 7.5, bottom -0.5
  // is below the pot's bottom; use C = 4.5: bottom 0.5, rim 8.5. Undisturbed surface 8;
  // displacement alone would lift it above 8.5, so liquid flows in until it is at 8.5.
  s.world.set_pose(s.cup, at(0, 4.5, 0));
  s.world.step();
  const VesselState pot = s.world.vessel(s.pot);
  const VesselState cup = s.world.vessel(s.cup);
  EXPECT_NEAR(pot.level + 10.0, 8.5, 1e-6);
  EXPECT_FALSE(cup.submerged);
  // Pot: A 8.5 = V_pot + a 8 (the cup's whole body below its rim); cup: the rest.
  const double v_pot = area(10) * 8.5 - area(3) * 8;
  EXPECT_NEAR(pot.volume_cc, v_pot, 1e-3);
  EXPECT_NEAR(cup.volume_cc, V - v_pot, 1e-3);
  testing::expect_exact_ledger(s.world);
}

TEST(Dip, TwoCupsDippedAtOnce) {
  World w(testing::audited());
  const VesselId p = testing::add_vessel(w, "cylinder:r=12,h=20", at(0, 10, 0), "pot", {area(12) * 10});
  const VesselDef a = testing::vessel_def("cylinder:r=3,h=8", at(-5, 10, 0), "a");  // bottom 6, rim 14
  const VesselId ia = w.add_vessel(a);
  const VesselDef b = testing::vessel_def("cylinder:r=3,h=8", at(5, 11, 0), "b");  // bottom 7, rim 15
  const VesselId ib = w.add_vessel(b);
  w.step();
  // A d = V + a (d - 6) + a (d - 7)
  const double V = area(12) * 10;
  const double d = (V - area(3) * 13) / (area(12) - 2 * area(3));
  EXPECT_NEAR(w.vessel(p).level + 10.0, d, 1e-6);
  EXPECT_TRUE(w.vessel(ia).dipped);
  EXPECT_TRUE(w.vessel(ib).dipped);
  testing::expect_exact_ledger(w);
}

TEST(Dip, UpsideDownCupOverLiquidTakesNothing) {
  PotAndCup s = pot_and_cup(area(10) * 10, 30);
  s.world.step();
  for (int i = 0; i <= 40; ++i) {
    s.world.set_pose(s.cup, at(0, 30 - 0.5 * i, 0, 0, M_PI));  // down to C = 10, rim at 6
    s.world.step();
  }
  const VesselState cup = s.world.vessel(s.cup);
  EXPECT_EQ(cup.volume_cc, 0.0);
  EXPECT_TRUE(std::isfinite(s.world.vessel(s.pot).level));
  EXPECT_GT(s.world.vessel(s.pot).level + 10.0, 10.0);  // it displaces (trapped air)
  testing::expect_exact_ledger(s.world);
}

}  // namespace
}  // namespace pourlab::liquid
