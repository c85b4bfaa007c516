// Liquid kinds with physics (issue 17, docs/slosh.md "Liquid kinds"): the built-ins, the
// viscous lip discharge (water exactly as the weir law, thicker liquids slower), the damping
// of the slosh, and bad physics refused.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "liquid/lip_flow.hpp"
#include "world_helpers.hpp"

namespace pourlab::liquid {
namespace {

using testing::at;

TEST(Kinds, TheBuiltInsAreOrderedByViscosityAndOthersAreNotBuiltIn) {
  double last = 0;
  for (const std::string& name : builtin_kind_names()) {
    const auto k = builtin_kind(name);
    ASSERT_TRUE(k.has_value()) << name;
    EXPECT_GT(k->viscosity, last) << name;  // water, milk, oil, syrup, honey
    EXPECT_GT(k->density, 0.8);
    EXPECT_LT(k->density, 1.5);
    last = k->viscosity;
  }
  EXPECT_EQ(builtin_kind_names().size(), 5u);
  EXPECT_EQ(builtin_kind("water")->viscosity, LiquidKind{}.viscosity);
  EXPECT_FALSE(builtin_kind("lemonade").has_value());
}

TEST(Kinds, ViscosityReducesTheLipDischargeAndWaterPoursAsTheWeirLaw) {
  const auto cup = geometry::parse_shape("cylinder:r=4,h=10");
  geometry::Orientation o;
  o.theta = 1.0;
  LipFlowParams water, inviscid;
  inviscid.kinematic_viscosity = 0;
  for (double h : {0.05, 0.3, 1.0}) EXPECT_EQ(weir_discharge(*cup, o, h, water), weir_discharge(*cup, o, h, inviscid));
  double last = weir_discharge(*cup, o, 0.5, water);
  for (const char* name : {"milk", "oil", "syrup", "honey"}) {
    LipFlowParams p;
    p.kinematic_viscosity = kinematic_viscosity(*builtin_kind(name));
    const double q = weir_discharge(*cup, o, 0.5, p);
    EXPECT_LT(q, last) << name;
    EXPECT_GT(q, 0) << name;
    last = q;
  }
  EXPECT_LT(last, 0.15 * weir_discharge(*cup, o, 0.5, water)) << "at 5 mm of head honey pours at a tenth of water";
}

/// What a cup of 190 cc of `kind` tilted to 60 degrees (36 cc over its capacity of 154) pours in
/// 2 s, and the largest slosh angle a sideways shake gives it.
struct KindRun {
  double poured = 0, slosh = 0;
};
KindRun run_kind(const std::string& kind) {
  KindRun r;
  for (int part = 0; part < 2; ++part) {
    WorldDef d = testing::audited();
    d.kinds = {*builtin_kind(kind)};
    World w(d);
    VesselDef cup = testing::vessel_def("cylinder:r=4,h=10", at(0, 20, 0, part == 0 ? 60 * std::numbers::pi / 180 : 0.0), "cup",
                                        {part == 0 ? 190.0 : 300.0});
    cup.pour = PourModel::weir;
    cup.discharge_coefficient = kLipDischargeCoefficient;
    const VesselId id = w.add_vessel(cup);
    for (int i = 0; i < 240; ++i) {
      if (part == 1 && i < 60) w.set_pose(id, at(0.5 * std::sin(21.0 * w.time()), 20, 0));
      w.step();
      r.slosh = std::max(r.slosh, w.vessel(id).slosh_angle);
    }
    if (part == 0) r.poured = to_cc(w.ledger().vessels[0].poured_out);
    testing::expect_exact_ledger(w);
  }
  return r;
}

TEST(Kinds, HoneyPoursSlowerAndSloshesLessThanWater) {
  const KindRun water = run_kind("water"), oil = run_kind("oil"), honey = run_kind("honey");
  EXPECT_GT(water.poured, 2.0);
  EXPECT_LT(oil.poured, water.poured);
  EXPECT_LT(honey.poured, 0.5 * water.poured);
  EXPECT_GT(water.slosh, 0.05);
  EXPECT_LT(honey.slosh, 0.5 * water.slosh);
}

TEST(Kinds, BadPhysicsIsRefused) {
  LiquidKind bad;
  bad.name = "bad";
  bad.viscosity = 0;
  World w;
  EXPECT_THROW(w.add_kind(bad), LiquidError);
  WorldDef d;
  bad.viscosity = 1;
  bad.density = std::nan("");
  d.kinds = {bad};
  EXPECT_THROW(World{d}, LiquidError);
}

}  // namespace
}  // namespace pourlab::liquid
