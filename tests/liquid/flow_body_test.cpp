// Flowing bodies as a model (issue 19; docs/flow.md): the ledger exact to the quantum with a
// body, depths never negative and never NaN on the hard cases (a dry basin, a dam break, a
// front wetting and drying cells, a step at the stability limit), a lake at rest over a step
// stays at rest, walls and round pots hold, kinds keep their own accounts, bad definitions
// are refused by name, and a world without a body is the world before issue 19.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/angles.hpp"
#include "liquid/flow_body.hpp"
#include "liquid/liquid.hpp"
#include "world_helpers.hpp"

namespace pourlab::liquid {
namespace {

/// A channel nx x nz cells of `cell` cm from the origin, liquid to `level` cm over x < dam.
BodyDef dam_def(int nx, int nz, double cell, double level, double dam_x) {
  BodyDef d;
  d.name = "dam";
  d.nx = nx;
  d.nz = nz;
  d.cell = cell;
  d.contents.push_back({{0.0, dam_x, 0.0, nz * cell}, level, 0});
  return d;
}

/// Every cell's depth finite and >= 0, every sampled velocity finite, the ledger exact.
void expect_sane(const World& w, BodyId b, const std::string& where) {
  const BodyState s = w.body(b);
  for (double h : w.body_depths(b)) {
    ASSERT_TRUE(std::isfinite(h)) << where;
    ASSERT_GE(h, 0.0) << where;
  }
  for (int j = 0; j < s.nz; ++j)
    for (int i = 0; i < s.nx; ++i) {
      const BodySample p = w.sample_body(b, s.origin.x() + (i + 0.5) * s.cell, s.origin.z() + (j + 0.5) * s.cell);
      ASSERT_TRUE(std::isfinite(p.u) && std::isfinite(p.w)) << where;
      ASSERT_LE(std::hypot(p.u, p.w), kBodyMaxSpeed * (1 + 1e-12)) << where;
    }
  const Ledger l = w.ledger();
  for (const LedgerAccount& a : l.kinds) ASSERT_EQ(a.error(), 0) << where;
}

/// sum over cells of h (u^2 + w^2) / 2 + g h^2 / 2 + g h b: the body's energy per unit
/// density and cell area (cm^4/s^2... per cm^2).
double energy(const World& w, BodyId b, const std::vector<double>& bed, double g) {
  const BodyState s = w.body(b);
  const std::vector<double> h = w.body_depths(b);
  double e = 0;
  for (int j = 0; j < s.nz; ++j)
    for (int i = 0; i < s.nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(i + s.nx * j);
      const BodySample p = w.sample_body(b, s.origin.x() + (i + 0.5) * s.cell, s.origin.z() + (j + 0.5) * s.cell);
      const double bc = bed.empty() ? 0.0 : bed[c];
      e += 0.5 * h[c] * (p.u * p.u + p.w * p.w) + 0.5 * g * h[c] * h[c] + g * h[c] * bc;
    }
  return e;
}

TEST(FlowBody, ADryBasinStaysDryInOneSubStep) {
  World w(testing::audited());
  BodyDef d;
  d.nx = 16;
  d.nz = 4;
  const BodyId b = w.add_body(d);
  for (int i = 0; i < 100; ++i) {
    w.step();
    EXPECT_EQ(w.body(b).substeps, 1);
  }
  expect_sane(w, b, "dry");
  EXPECT_EQ(w.body(b).volume_cc, 0.0);
  EXPECT_EQ(w.ledger().total.in_bodies, 0);
}

TEST(FlowBody, ADamBreakKeepsEveryQuantumAndNoDepthGoesNegative) {
  World w(testing::audited());
  const BodyId b = w.add_body(dam_def(100, 4, 1.0, 10.0, 30.0));
  const Quanta start = w.ledger().total.in_bodies;
  EXPECT_EQ(start, to_quanta(30 * 4 * 10.0));
  for (int i = 0; i < 120; ++i) {
    w.step();
    expect_sane(w, b, "step " + std::to_string(i));
    ASSERT_EQ(w.ledger().total.in_bodies, start) << i;  // closed basin: nothing leaves
  }
  // Half a second on, the front has run far beyond the dam (Ritter: 2 sqrt(g h0) t = 99 cm
  // at the tip; a first-order scheme's tip is thinner and behind it, docs/flow.md).
  EXPECT_GT(w.sample_body(b, 60.5, 2.0).depth, 0.1);
  // The water is a body in the ledger's new column, not in a vessel.
  EXPECT_EQ(w.ledger().total.in_vessels, 0);
}

TEST(FlowBody, ALakeAtRestOverAStepStaysAtRest) {
  // The hydrostatic reconstruction's promise: a level surface over an uneven bed (a step of
  // 3 cm and a bump of 5 cm that sticks out of the water) has no velocity to make.
  World w(testing::audited());
  BodyDef d;
  d.nx = 40;
  d.nz = 6;
  d.bed.assign(240, 0.0);
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 40; ++i) d.bed[i + 40 * j] = (i >= 20 ? 3.0 : 0.0) + (i == 10 && j == 2 ? 5.0 : 0.0);
  d.contents.push_back({{0, 40, 0, 6}, 4.0, 0});
  const BodyId b = w.add_body(d);
  for (int i = 0; i < 240; ++i) w.step();
  expect_sane(w, b, "lake");
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 40; ++i) {
      const BodySample p = w.sample_body(b, i + 0.5, j + 0.5);
      if (i == 10 && j == 2) {
        EXPECT_EQ(p.depth, 0.0);  // the bump stays dry
        continue;
      }
      EXPECT_NEAR(p.surface, 4.0, 1e-8) << i << "," << j;
      EXPECT_LT(std::hypot(p.u, p.w), 1e-6) << i << "," << j;
    }
}

TEST(FlowBody, AFrontOverABumpWetsAndDriesCellsAndStaysSane) {
  // A surge over a one-cell bump that stands 1 cm out of a 0.5 cm layer: the bump's cell is
  // dry, wets when the surge and its reflections pass, and dries as its film runs off both
  // sides; every step stays exact and sane.
  World w(testing::audited());
  BodyDef d;
  d.nx = 60;
  d.nz = 1;
  d.bed.assign(60, 0.0);
  d.bed[40] = 1.5;
  d.contents.push_back({{0, 20, 0, 1}, 3.0, 0});
  d.contents.push_back({{20, 60, 0, 1}, 0.5, 0});
  const BodyId b = w.add_body(d);
  int changes = 0;
  bool wet = w.sample_body(b, 40.5, 0.5).depth >= kBodyDryDepth;
  EXPECT_FALSE(wet);
  for (int i = 0; i < 2400; ++i) {
    w.step();
    expect_sane(w, b, "step " + std::to_string(i));
    const bool now = w.sample_body(b, 40.5, 0.5).depth >= kBodyDryDepth;
    changes += now != wet;
    wet = now;
  }
  std::printf("wet/dry changes %d\n", changes);
  EXPECT_GE(changes, 2);
}

TEST(FlowBody, SubStepsKeepTheStabilityConditionAndEnergyNeverGrows) {
  // A 1/30 s world step over 50 cm of water in 0.5 cm cells asks for many sub-steps
  // (sqrt(g h) = 221 cm/s: dt (a_x + a_z) / dx = 29 at one sub-step); taken at the limit
  // kBodyCourant, the HLL scheme only dissipates: the energy of a dam break in a closed
  // basin never rises, and nothing is NaN.
  WorldDef def = testing::audited();
  def.dt = 1.0 / 30.0;
  World w(def);
  BodyDef d = dam_def(64, 8, 0.5, 50.0, 16.0);
  d.contents.push_back({{0, 32, 0, 4}, 20.0, 0});
  const BodyId b = w.add_body(d);
  double e = energy(w, b, {}, 981.0);
  for (int i = 0; i < 60; ++i) {
    w.step();
    expect_sane(w, b, "step " + std::to_string(i));
    const double now = energy(w, b, {}, 981.0);
    EXPECT_LE(now, e * (1 + 1e-9)) << i;
    e = now;
    const double c = std::sqrt(981.0 * w.body(b).max_depth);
    EXPECT_GE(w.body(b).substeps, static_cast<int>(def.dt * 2 * c / (kBodyCourant * 0.5) * 0.5)) << i;
  }
  EXPECT_GT(w.body(b).substeps, 20);
}

TEST(FlowBody, ARoundPotsWallsHoldAndItsCornersStayEmpty) {
  World w(testing::audited());
  BodyDef d;
  d.nx = d.nz = 20;
  d.round = true;
  d.contents.push_back({{0, 10, 0, 20}, 6.0, 0});
  const BodyId b = w.add_body(d);
  const Quanta start = w.ledger().total.in_bodies;
  for (int i = 0; i < 240; ++i) w.step();
  expect_sane(w, b, "pot");
  EXPECT_EQ(w.ledger().total.in_bodies, start);
  EXPECT_FALSE(w.sample_body(b, 0.5, 0.5).inside);  // a corner is wall
  EXPECT_EQ(w.body_depths(b)[0], 0.0);
  EXPECT_GT(w.sample_body(b, 15.5, 10.5).depth, 1.0);  // it spread to the far side
}

TEST(FlowBody, KindsKeepTheirOwnAccountsExactly) {
  World w(testing::audited());
  const KindId dye = w.add_kind(LiquidKind{"dye"});
  BodyDef d = dam_def(50, 3, 1.0, 8.0, 20.0);
  d.contents.push_back({{0, 5, 0, 3}, 9.0, dye});  // tops the first cells up with dye
  d.outflows.push_back({BodySide::x_max});
  const BodyId b = w.add_body(d);
  const Ledger l0 = w.ledger();
  EXPECT_GT(l0.kinds[dye].in_bodies, 0);
  for (int i = 0; i < 600; ++i) w.step();
  const Ledger l = w.ledger();
  for (KindId k : {KindId{0}, dye}) {
    EXPECT_EQ(l.kinds[k].error(), 0);
    EXPECT_EQ(l.kinds[k].in_bodies + l.bodies[0].outflow_by_kind[k], l0.kinds[k].in_bodies);
  }
  EXPECT_GT(l.bodies[0].outflow_by_kind[dye], 0);  // the dye reached the brink
  EXPECT_EQ(l.kinds[dye].drained, l.bodies[0].outflow_by_kind[dye]);
  expect_sane(w, b, "kinds");
}

TEST(FlowBody, AnInflowAndABrinkBalanceInTheLedger) {
  World w(testing::audited());
  BodyDef d;
  d.nx = 40;
  d.nz = 2;
  d.inflows.push_back({"spring", {0, 2, 0, 2}, 50.0, 0, true});
  d.outflows.push_back({BodySide::x_max});
  const BodyId b = w.add_body(d);
  for (int i = 0; i < 1200; ++i) w.step();
  const Ledger l = w.ledger();
  EXPECT_EQ(l.total.emitted, l.bodies[0].inflow);
  EXPECT_EQ(l.bodies[0].inflow, 1200 * to_quanta(50.0 / 120.0));
  EXPECT_GT(l.bodies[0].outflow, 0);
  EXPECT_EQ(l.total.in_bodies + l.total.drained, l.total.emitted);
  w.set_body_inflow(b, 0, false, 50.0);
  const Quanta before = w.ledger().total.emitted;
  w.step();
  EXPECT_EQ(w.ledger().total.emitted, before);
  expect_sane(w, b, "spring");
}

TEST(FlowBody, AWorldWithoutABodyIsObservedAndHashedAsBefore) {
  struct Recorder : StageObserver {
    std::vector<std::string> seen;
    void begin(Stage s) override { seen.push_back(stage_name(s)); }
    void end(Stage) override {}
  } without, with;
  World a;
  a.step(&without);
  EXPECT_EQ(without.seen, (std::vector<std::string>{"move", "catch", "dip", "overflow", "taps"}));
  World b;
  b.add_body(dam_def(8, 2, 1.0, 2.0, 4.0));
  b.step(&with);
  EXPECT_EQ(with.seen.back(), "flow");
  EXPECT_NE(a.state_hash(), b.state_hash());
  EXPECT_EQ(a.ledger().bodies.size(), 0u);
}

TEST(FlowBody, SameBodySameHashAndACopyContinuesIdentically) {
  World a(testing::audited());
  a.add_body(dam_def(40, 4, 1.0, 5.0, 10.0));
  for (int i = 0; i < 30; ++i) a.step();
  World b = a;
  EXPECT_EQ(a.state_hash(), b.state_hash());
  for (int i = 0; i < 30; ++i) {
    a.step();
    b.step();
  }
  EXPECT_EQ(a.state_hash(), b.state_hash());
  World c(testing::audited());
  c.add_body(dam_def(40, 4, 1.0, 5.0, 10.0));
  for (int i = 0; i < 59; ++i) c.step();
  EXPECT_NE(a.state_hash(), c.state_hash());  // one step behind
}

TEST(FlowBody, BadDefinitionsAreRefusedByName) {
  World w;
  const auto refused = [&](BodyDef d, const std::string& part) {
    try {
      w.add_body(d);
      ADD_FAILURE() << "accepted: " << part;
    } catch (const LiquidError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  BodyDef d;
  d.name = "basin";
  BodyDef g = d;
  g.nx = 0;
  refused(g, "basin': grid must be 1..1024");
  g = d;
  g.cell = std::nan("");
  refused(g, "cell must be");
  g = d;
  g.bed = {1.0, 2.0};
  refused(g, "bed has 2 heights for 256 cells");
  g = d;
  g.contents.push_back({{0, 1, 0, 1}, -1.0, 0});
  refused(g, "contents[1]: level");
  g = d;
  g.contents.push_back({{0, 1, 0, 1}, 1.0, 7});
  refused(g, "no liquid kind 7");
  g = d;
  g.inflows.push_back({"tap", {2, 1, 0, 1}, 1.0, 0, true});
  refused(g, "inflow 'tap': region needs x0 <= x1");
  g = d;
  g.inflows.push_back({"tap", {0, 1, 0, 1}, 1e9, 0, true});
  refused(g, "rate must be in");
  w.add_body(d);
  refused(d, "exists already");
  EXPECT_THROW(w.set_body_inflow(w.find_body("basin"), 0, true, 1.0), LiquidError);
  g = d;
  g.name = "sea";
  g.nx = g.nz = 1024;
  refused(g, "hold at most 262144 cells together");
  EXPECT_THROW(w.body(BodyId{9}), LiquidError);
  WorldDef sideways;
  sideways.gravity = Vec3(100.0, -981.0, 0.0);
  World s(sideways);
  EXPECT_THROW(s.add_body(d), LiquidError);
}

}  // namespace
}  // namespace pourlab::liquid

namespace pourlab::liquid {
namespace {

TEST(FlowBodyInteraction, AStreamLandingInABodyJoinsItAtItsCell) {
  // A tap 20 cm over a 40 x 4 cm basin holding 1 cm of water, aimed down at x = 10 cm and
  // slanted along +x: all it pours joins the body (nothing spilled, none drained), first
  // at the cells under it, and its horizontal momentum drives the water along +x.
  WorldDef def = testing::audited();
  def.has_floor = true;
  World w(def);
  BodyDef d;
  d.nx = 40;
  d.nz = 4;
  d.origin = Vec3(0.0, 1.0, 0.0);  // the basin's floor 1 cm above the table
  d.contents.push_back({{0, 40, 0, 4}, 1.0, 0});
  const BodyId b = w.add_body(d);
  TapDef t = testing::tap_def(Vec3(10.0, 21.0, 2.0), 100.0, 0.3);
  t.direction = Vec3(1.0, -1.0, 0.0);
  t.speed = 50.0;
  w.add_tap(t);
  const Quanta start = w.ledger().total.in_bodies;
  double push = 0;
  for (int i = 0; i < 240; ++i) {
    w.step();
    if (i == 60) push = w.sample_body(b, 16.5, 2.0).u;
  }
  const Ledger l = w.ledger();
  EXPECT_EQ(l.total.error(), 0);
  EXPECT_EQ(l.total.spilled, 0);
  EXPECT_EQ(l.total.drained, 0);
  EXPECT_GT(l.bodies[0].caught, to_quanta(150.0));
  EXPECT_EQ(l.total.in_bodies, start + l.bodies[0].caught);
  EXPECT_EQ(l.total.emitted, l.bodies[0].caught + l.total.in_flight);
  EXPECT_GT(push, 0.0);  // pushed along +x, downstream of where the stream lands
  expect_sane(w, b, "stream");
}

TEST(FlowBodyInteraction, ParticlesBesideABodyFallPastIt) {
  WorldDef def = testing::audited();
  def.has_floor = true;
  World w(def);
  BodyDef d;
  d.nx = 10;
  d.nz = 10;
  d.origin = Vec3(0.0, 1.0, 0.0);
  w.add_body(d);
  for (int i = 0; i < 20; ++i) w.emit_particle(Vec3(-2.0, 5.0 + i, 5.0), Vec3::Zero());
  for (int i = 0; i < 120; ++i) w.step();
  const Ledger l = w.ledger();
  EXPECT_EQ(l.bodies[0].caught, 0);
  EXPECT_EQ(l.total.spilled, 20 * w.quanta_per_particle());
}

}  // namespace
}  // namespace pourlab::liquid

namespace pourlab::liquid {
namespace {

/// A channel 100 x 6 cells of 1 cm, fed 2000 cc/s at x < 5 over a flat bed to a brink at
/// x = 100 (critical flow: about 4.8 cm deep at 70 cm/s), run for 5 s; and a small jug
/// (r = 1, 4 long) tilted 60 degrees in it at x = 60, its mouth facing upstream (theta =
/// +60 degrees turns its mouth towards -x) or downstream. (Lying on its side it would hold
/// nothing: the model's capacity is what lies below the rim's lowest point.)
struct JugInAChannel {
  explicit JugInAChannel(double theta) : w(testing::audited()) {
    BodyDef d;
    d.nx = 100;
    d.nz = 6;
    d.contents.push_back({{0, 100, 0, 6}, 5.0, 0});
    d.inflows.push_back({"spring", {0, 5, 0, 6}, 2000.0, 0, true});
    d.outflows.push_back({BodySide::x_max});
    body = w.add_body(d);
    for (int i = 0; i < 600; ++i) w.step();
    jug = testing::add_vessel(w, "cylinder:r=1,h=4", testing::at(60.0, 2.0, 3.0, theta), "jug");
  }
  World w;
  BodyId body;
  VesselId jug;
};

TEST(FlowBodyInteraction, AJugHeldAgainstTheCurrentFillsFasterThanOneHeldWithIt) {
  JugInAChannel against(60 * kDegree), with(-60 * kDegree);
  const double u = against.w.sample_body(against.body, 60.5, 3.5).u;
  EXPECT_GT(u, 30.0);  // the channel runs along +x
  double a = 0, b = 0;
  // Two steps: the jug (7.1 cc at this tilt) is full within 0.1 s either way.
  for (int i = 0; i < 2; ++i) {
    against.w.step();
    with.w.step();
  }
  a = against.w.vessel(against.jug).volume_cc;
  b = with.w.vessel(with.jug).volume_cc;
  std::printf("after 2 steps: against the current %.3f cc, with it %.3f cc (flow %.1f cm/s)\n", a, b, u);
  EXPECT_GT(a, 0.0);
  EXPECT_GT(b, 0.0);
  EXPECT_GT(a, 1.2 * b);
  // Exact: what the jug holds is what the body gave.
  for (World* w : {&against.w, &with.w}) {
    const Ledger l = w->ledger();
    EXPECT_EQ(l.total.error(), 0);
    EXPECT_EQ(l.bodies[0].drawn, l.vessels[0].inflow);
    EXPECT_EQ(l.total.in_vessels, l.bodies[0].drawn);
  }
  // Lifted out, it keeps what it holds (tilted it holds less than its upright 12.6 cc, and
  // never took more than that).
  for (int i = 0; i < 240; ++i) against.w.step();
  const double full = against.w.vessel(against.jug).volume_cc;
  EXPECT_LE(full, against.w.vessel(against.jug).capacity_cc + 1e-9);
  against.w.set_pose(against.jug, testing::at(60.0, 30.0, 3.0, 60 * kDegree));
  for (int i = 0; i < 60; ++i) against.w.step();
  EXPECT_EQ(against.w.vessel(against.jug).volume_cc, full);
}

TEST(FlowBodyInteraction, ACupPushedUnderAStillSurfaceFillsToItsCapacity) {
  World w(testing::audited());
  BodyDef d;
  d.nx = d.nz = 20;
  d.contents.push_back({{0, 20, 0, 20}, 10.0, 0});
  w.add_body(d);
  const VesselId cup = testing::add_vessel(w, "cylinder:r=2,h=4", testing::at(10.0, 30.0, 10.0), "cup");
  for (int i = 0; i < 30; ++i) w.step();
  EXPECT_EQ(w.vessel(cup).volume_cc, 0.0);  // held above: nothing
  w.set_pose(cup, testing::at(10.0, 6.0, 10.0));  // its rim at y = 8, under the surface at 10
  for (int i = 0; i < 240; ++i) w.step();
  EXPECT_NEAR(w.vessel(cup).volume_cc, w.vessel(cup).capacity_cc, 1e-6);
  EXPECT_EQ(w.ledger().total.error(), 0);
}

}  // namespace
}  // namespace pourlab::liquid

namespace pourlab::liquid {
namespace {

TEST(FlowBodyInteraction, AJugSweptThroughTheBodyAtTenMetresASecondStaysExact) {
  // The hard case: a jug pushed through the channel at 1000 cm/s, in and out of the
  // water every few steps, a stream falling into the body meanwhile. No NaN, no negative
  // depth, no quantum lost, never more in the jug than it holds.
  JugInAChannel c(60 * kDegree);
  TapDef t = testing::tap_def(Vec3(30.0, 20.0, 3.0), 200.0, 0.5);
  c.w.add_tap(t);
  for (int i = 0; i < 240; ++i) {
    const double x = 5.0 + std::fmod(1000.0 * i / 120.0, 90.0);
    c.w.set_pose(c.jug, testing::at(x, 2.0, 3.0, 60 * kDegree));
    c.w.step();
    expect_sane(c.w, c.body, "step " + std::to_string(i));
    const VesselState v = c.w.vessel(c.jug);
    ASSERT_TRUE(std::isfinite(v.volume_cc));
    ASSERT_LE(v.volume_cc, v.capacity_cc + 1e-6) << i;
  }
  EXPECT_GT(c.w.vessel(c.jug).volume_cc, 0.0);
}

}  // namespace
}  // namespace pourlab::liquid

namespace pourlab::liquid {
namespace {

TEST(FlowBodyInteraction, ALadleStirredInCirclesSetsThePotTurning) {
  // A ladle (hemisphere r = 3) moved round a circle of 8 cm at 1 turn a second in a round
  // pot 30 cm across holding 8 cm of water: after 3 s the water turns the ladle's way (its
  // angular momentum about the pot's axis has the ladle's sign), and nothing is lost.
  World w(testing::audited());
  BodyDef d;
  d.nx = d.nz = 30;
  d.round = true;
  d.origin = Vec3(-15.0, 0.0, -15.0);
  d.contents.push_back({{-15, 15, -15, 15}, 8.0, 0});
  const BodyId b = w.add_body(d);
  const Quanta start = w.ledger().total.in_bodies;
  const auto at_time = [](double t) { return testing::at(8.0 * std::cos(2 * M_PI * t), 6.0, -8.0 * std::sin(2 * M_PI * t)); };
  const VesselId ladle = testing::add_vessel(w, "hemisphere:r=3", at_time(0), "ladle");
  for (int i = 1; i <= 360; ++i) {
    w.set_pose(ladle, at_time(i / 120.0));
    w.step();
  }
  // L = sum over cells of (x w - z u) h. The ladle at (8 cos, -8 sin) has
  // x dz/dt - z dx/dt = -64 * 2 pi < 0: the water's must have that sign too.
  double turning = 0;
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 30; ++i) {
      const double x = -15 + i + 0.5, z = -15 + j + 0.5;
      const BodySample p = w.sample_body(b, x, z);
      turning += (x * p.w - z * p.u) * p.depth;
    }
  std::printf("angular momentum of the pot's water: %.1f cm^4/s\n", turning);
  EXPECT_LT(turning, -100.0);
  // The ladle fills through its mouth and, swung round, pours some back over its rim, which
  // falls back into the pot: every quantum is in the pot, the ladle or the air between.
  const Ledger l = w.ledger();
  EXPECT_EQ(l.total.in_bodies + l.total.in_vessels + l.total.in_flight, start);
  EXPECT_GT(l.bodies[0].caught, 0);
  expect_sane(w, b, "stirred");
}

}  // namespace
}  // namespace pourlab::liquid
