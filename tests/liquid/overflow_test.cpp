// Overflow (17)-(18): instant (the paper) and weir pour models; tilting past 90 degrees
// while full; mixtures pour in proportion.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/geometry.hpp"
#include "liquid/liquid.hpp"
#include "world_helpers.hpp"

namespace pourlab::liquid {
namespace {

using testing::at;

constexpr double kDeg = M_PI / 180.0;

World full_hemisphere(PourModel model, VesselId& id) {
  WorldDef d = testing::audited();
  d.has_floor = true;
  d.floor_height = 0;
  World w(d);
  VesselDef cup = testing::vessel_def("hemisphere:r=5", at(0, 20, 0), "cup");
  cup.contents_cc = {cup.shape->capacity({})};
  cup.pour = model;
  id = w.add_vessel(cup);
  return w;
}

TEST(Overflow, InstantPoursTheWholeExcessInOneStep) {
  VesselId id;
  World w = full_hemisphere(PourModel::instant, id);
  w.set_pose(id, at(0, 20, 0, 0, 45 * kDeg));
  w.step();
  const VesselState s = w.vessel(id);
  // Within one particle (0.1 cc): the sub-particle rest is carried.
  EXPECT_NEAR(s.volume_cc, s.capacity_cc, 0.1);
  EXPECT_GE(s.volume_cc, s.capacity_cc - 1e-9);
  const double sa = std::sin(45 * kDeg);
  EXPECT_NEAR(s.capacity_cc, M_PI * 125 / 3 * (1 - sa) * (1 - sa) * (2 + sa), 0.05);
  bool overflowed = false, poured = false;
  for (const Event& e : w.take_events()) {
    overflowed |= e.type == EventType::overflowed;
    poured |= e.type == EventType::poured && e.vessel == id;
  }
  EXPECT_TRUE(overflowed && poured);
  testing::expect_exact_ledger(w);
}

TEST(Overflow, WeirPoursAtAFiniteRate) {
  VesselId id;
  World w = full_hemisphere(PourModel::weir, id);
  w.set_pose(id, at(0, 20, 0, 0, 45 * kDeg));
  w.step();
  const double cap = w.vessel(id).capacity_cc;
  const double full = w.shape(id).capacity({});
  const double after_one = w.vessel(id).volume_cc;
  EXPECT_GT(after_one, cap + 0.5 * (full - cap));  // most of the excess is still there
  double last = after_one;
  for (int i = 0; i < 600; ++i) {
    w.step();
    const double v = w.vessel(id).volume_cc;
    EXPECT_LE(v, last + 1e-12);  // never refills
    last = v;
  }
  // 5 s later nearly all the excess has gone (the last of it trickles: the weir's rate
  // falls with the head; tests/liquid/lip_flow_test.cpp checks the law itself).
  EXPECT_LT(last - cap, 0.05 * (full - cap));
  EXPECT_GE(last, cap - 1e-9);
  testing::expect_exact_ledger(w);
}

TEST(Overflow, TiltedPastNinetyDegreesWhileFullEmptiesCompletely) {
  for (PourModel model : {PourModel::instant, PourModel::weir}) {
    VesselId id;
    World w = full_hemisphere(model, id);
    for (int i = 1; i <= 60; ++i) {
      w.set_pose(id, at(0, 20, 0, 0, 2.0 * i * kDeg));  // to 120 degrees in 0.5 s
      w.step();
    }
    for (int i = 0; i < 240; ++i) w.step();
    EXPECT_EQ(w.vessel(id).volume_cc, 0.0) << pour_model_name(model);
    const Ledger l = w.ledger();
    EXPECT_EQ(l.total.spilled + l.total.in_flight, l.total.initial);
    testing::expect_exact_ledger(w);
  }
}

TEST(Overflow, MixturePoursInProportion) {
  WorldDef d = testing::audited();
  d.kinds.push_back(LiquidKind{"syrup", {0.8f, 0.5f, 0.1f}});
  d.has_floor = true;
  World w(d);
  VesselDef jug = testing::vessel_def("cylinder:r=4,h=12", at(0, 20, 0), "jug", {400, 200});  // 2 : 1
  jug.pour = PourModel::weir;
  const VesselId id = w.add_vessel(jug);
  for (int i = 1; i <= 120; ++i) {
    w.set_pose(id, at(0, 20, 0, 0, 0.5 * i * kDeg));
    w.step();
  }
  const Ledger l = w.ledger();
  const double out_water = to_cc(l.kinds[0].in_flight + l.kinds[0].spilled);
  const double out_syrup = to_cc(l.kinds[1].in_flight + l.kinds[1].spilled);
  ASSERT_GT(out_water, 10.0);
  EXPECT_NEAR(out_water / out_syrup, 2.0, 0.05);
  const VesselState s = w.vessel(id);
  EXPECT_NEAR(s.volume_by_kind_cc[0] / s.volume_by_kind_cc[1], 2.0, 0.01);
  testing::expect_exact_ledger(w);
}

TEST(Overflow, CatchingIntoAFullCupPoursTheExcess) {
  WorldDef d = testing::audited();
  World w(d);
  VesselDef cup = testing::vessel_def("cylinder:r=3,h=6", at(0, 3, 0));
  cup.contents_cc = {cup.shape->capacity({})};
  const VesselId id = w.add_vessel(cup);
  testing::add_tap(w, Vec3(0, 20, 0), 30);
  for (int i = 0; i < 240; ++i) w.step();
  EXPECT_LE(w.vessel(id).volume_cc, w.vessel(id).capacity_cc + 0.1);
  EXPECT_GT(w.ledger().vessels[id.index].poured_out, 0);
  testing::expect_exact_ledger(w);
}

}  // namespace
}  // namespace pourlab::liquid
