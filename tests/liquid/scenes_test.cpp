// The built-in scenes of `pourlab sim`: the paper's experiment does what the issue says
// (catch, hold, pour into the cube, skim), rain balances, and both are deterministic.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "core/errors.hpp"
#include "scenes/scene.hpp"
#include "world_helpers.hpp"

namespace pourlab::scenes {
namespace {

std::unique_ptr<Scene> make(const std::string& name, std::uint64_t seed,
                            std::vector<std::pair<std::string, std::string>> set = {}) {
  SceneOptions o(name, seed, std::move(set));
  return make_scene(name, o);
}

std::uint64_t run(Scene& s, std::uint64_t steps) {
  for (std::uint64_t i = 0; i < steps; ++i) {
    s.before_step(s.world().time() + s.world().def().dt);
    s.world().step();
  }
  return s.world().state_hash();
}

TEST(Scenes, PaperCatchesPoursAndSkims) {
  // With the surface level (the paper's model) all the cup caught goes into the cube. With
  // it sloshing, the hand's move over the cube at the paper's gravity (57.6 cm/s^2: the
  // move's 40 cm/s^2 tilts the surface by 35 degrees, where the hemisphere holds 61 cc of its
  // 84) washes some over the rim on the way, onto the table (docs/slosh.md).
  for (const char* slosh : {"0", "1"}) {
    SCOPED_TRACE(std::string("slosh=") + slosh);
    auto s = make("paper", 1, {{"slosh", slosh}});
    liquid::World& w = s->world();
    const liquid::VesselId cup = w.find_vessel("hemisphere"), cube = w.find_vessel("cube");
    run(*s, 5 * 120);  // caught and holding
    const double caught = w.vessel(cup).volume_cc;
    EXPECT_NEAR(caught, 24.0 * 3.5, 1.0);  // the tap ran 3.5 s at 24 cc/s, all into the cup
    run(*s, 7 * 120);  // poured into the cube, upright again
    EXPECT_LT(w.vessel(cup).volume_cc, 1.0);
    const double spilled = liquid::to_cc(w.ledger().total.spilled);
    if (slosh[0] == '0') EXPECT_EQ(spilled, 0.0);
    else EXPECT_GT(spilled, 5.0);
    EXPECT_NEAR(w.vessel(cube).volume_cc + spilled, 10800.0 + caught, 1.0);
    run(*s, 6 * 120);  // dipped, filled, lifted out
    EXPECT_NEAR(w.vessel(cup).volume_cc, w.shape(cup).capacity({}), 0.2);
    EXPECT_FALSE(w.vessel(cup).dipped);
    liquid::testing::expect_exact_ledger(w);
  }
}

/// What the carry scene's cup lost (cc) over its whole schedule.
double carry_spill(const std::string& accel, const std::string& slosh = "1", const std::string& distance = "40") {
  auto s = make("carry", 1, {{"accel", accel}, {"slosh", slosh}, {"distance", distance}});
  liquid::World& w = s->world();
  const liquid::VesselId cup = s->held();
  const double before = w.vessel(cup).volume_cc;
  run(*s, s->default_steps());
  liquid::testing::expect_exact_ledger(w);
  // The carry ends where it should, still, and with a still surface settling.
  EXPECT_NEAR(w.vessel(cup).pose.position.x(), std::stod(distance), 1e-9);
  return before - w.vessel(cup).volume_cc;
}

TEST(Scenes, AGentleCarrySpillsNothingAndAHardOneSpillsMoreTheHarderItIs) {
  EXPECT_LT(carry_spill("20"), 1e-6);
  const double hard = carry_spill("150"), harder = carry_spill("400");
  EXPECT_GT(hard, 0.5);
  EXPECT_GT(harder, hard + 0.5);
  // With the surface kept level no carry spills (the paper's model).
  EXPECT_LT(carry_spill("400", "0"), 1e-6);
}

// The spill grows smoothly with the acceleration (docs/slosh.md, "A carry"). Over a fixed
// distance it need not: the braking meets the surface at another phase of its swing at each
// acceleration (the linear swing after it is (a/g) sqrt(5 - 4 cos wT), T the time spent
// accelerating). At a fixed T (distance = a T^2, T = 0.447 s, the worst phase) the linear
// swing is proportional to a, so more drive must never spill less, and the growth must come
// in steps, not one jump.
TEST(Scenes, AtAFixedAccelerationTimeTheSpillGrowsSmoothlyWithTheAcceleration) {
  const std::vector<int> accels = {60, 80, 100, 120, 140, 160, 180, 200, 250};
  std::vector<double> spill;
  for (int a : accels) spill.push_back(carry_spill(std::to_string(a), "1", std::to_string(a / 5)));
  EXPECT_LT(spill.front(), 1e-6) << "60 cm/s^2 keeps the surface under the rim";
  EXPECT_GT(spill.back(), 30.0);
  for (std::size_t i = 1; i < spill.size(); ++i) {
    SCOPED_TRACE(accels[i]);
    EXPECT_GE(spill[i], spill[i - 1]);
    EXPECT_LT(spill[i] - spill[i - 1], 0.4 * spill.back()) << "no jump";
  }
}

/// What the pour scene's cup holds (cc) `seconds` into its schedule.
double pour_holds(const std::string& rate, const std::string& to, const std::string& slosh, double seconds) {
  auto s = make("pour", 1, {{"rate", rate}, {"to", to}, {"until", "6"}, {"pour", "weir"}, {"slosh", slosh}});
  liquid::World& w = s->world();
  run(*s, static_cast<std::uint64_t>(std::llround(seconds * 120)));
  liquid::testing::expect_exact_ledger(w);
  return w.vessel(s->held()).volume_cc;
}

// The cup of the reference pour (cylinder r = 4, h = 10, 300 cc, turned about its rim) holds
// its 300 cc upright up to 45.2 degrees. Turned there slowly it loses nothing; turned there
// quickly, its surface lags and washes over the lip (issue 17: real water loses several cc;
// the level surface of the paper's model, nothing).
TEST(Scenes, AQuickTiltThatStopsBelowTheSpillAngleWashesOverTheLip) {
  EXPECT_EQ(pour_holds("10", "44", "1", 6.0), 300.0) << "a slow tilt keeps it all";
  EXPECT_EQ(pour_holds("120", "44", "0", 6.0), 300.0) << "the level surface keeps it all";
  const double quick = 300.0 - pour_holds("120", "44", "1", 6.0);
  EXPECT_GT(quick, 2.0);
  EXPECT_LT(quick, 30.0);
  EXPECT_GT(300.0 - pour_holds("240", "44", "1", 6.0), quick) << "quicker, more";
}

// After a quick tilt past it, the water's own momentum keeps it running over the lip: seconds
// after the tilt stops at 70 degrees the sloshing cup holds several cc less than the level
// surface's, which has almost stopped pouring (issue 17).
TEST(Scenes, AfterAQuickTiltPastTheSpillAngleTheMomentumKeepsItPouring) {
  for (const double t : {2.0, 3.5, 5.0}) {
    SCOPED_TRACE(t);
    const double level = pour_holds("240", "70", "0", t), sloshing = pour_holds("240", "70", "1", t);
    EXPECT_LT(sloshing, level - 5.0);
    EXPECT_GT(sloshing, level - 40.0);
  }
}

TEST(Scenes, SameSeedSameHash) {
  auto a = make("paper", 5), b = make("paper", 5);
  EXPECT_EQ(run(*a, 600), run(*b, 600));
  auto r1 = make("rain", 2, {{"particles", "3000"}, {"vessels", "9"}});
  auto r2 = make("rain", 2, {{"particles", "3000"}, {"vessels", "9"}});
  auto r3 = make("rain", 3, {{"particles", "3000"}, {"vessels", "9"}});
  EXPECT_EQ(run(*r1, 120), run(*r2, 120));
  EXPECT_NE(r1->world().state_hash(), run(*r3, 120));
  liquid::testing::expect_exact_ledger(r1->world());
}

TEST(Scenes, RainWithAndWithoutColumnsCatchesSpillsAndHoldsTheSame) {
  // The columns shortcut (--set columns=0 turns it off) moves nothing differently: the
  // cups overflow, the table is wet, and every quantum is where it is without it.
  auto on = make("rain", 4, {{"particles", "20000"}, {"vessels", "4"}});
  auto off = make("rain", 4, {{"particles", "20000"}, {"vessels", "4"}, {"columns", "0"}});
  run(*on, 150);
  run(*off, 150);
  const liquid::World &a = on->world(), &b = off->world();
  EXPECT_GT(a.last_step_stats().columns, a.particles().size() / 2);
  EXPECT_EQ(b.last_step_stats().columns, 0u);
  const liquid::Ledger la = a.ledger(), lb = b.ledger();
  EXPECT_EQ(la.total.in_vessels, lb.total.in_vessels);
  EXPECT_EQ(la.total.in_flight, lb.total.in_flight);
  EXPECT_EQ(la.total.spilled, lb.total.spilled);
  EXPECT_GT(la.total.spilled, 0);
  for (std::size_t v = 0; v < a.vessel_count(); ++v)
    EXPECT_EQ(a.vessel_quanta(a.vessel_id(v), 0), b.vessel_quanta(b.vessel_id(v), 0)) << v;
  EXPECT_THROW(make("rain", 1, {{"columns", "2"}}), InputError);
}

TEST(Scenes, BadOptionsNameTheProblem) {
  EXPECT_THROW(make("nope", 1), InputError);
  EXPECT_THROW(make("rain", 1, {{"particles", "-5"}}), InputError);
  EXPECT_THROW(make("rain", 1, {{"vessles", "5"}}), InputError);
  EXPECT_THROW(make("paper", 1, {{"gravity", "nan"}}), InputError);
  EXPECT_THROW(make("paper", 1, {{"pour", "drip"}}), InputError);
  EXPECT_THROW(SceneOptions::parse_pair("novalue"), InputError);
  try {
    make("rain", 1, {{"vessles", "5"}});
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vessels"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pourlab::scenes

namespace pourlab::scenes {
namespace {

TEST(Scenes, TheChannelRunsSteadyOverItsCrestAndItsDyeArrivesDownstreamLater) {
  // 1000 cc/s into a 10 cm wide channel: after 20 s the brink passes what the spring brings
  // (steady), and the dye let in at 1-1.5 s reaches x = 60 cm before x = 140 cm.
  auto s = make("channel", 1, {{"dye", "50"}});
  liquid::World& w = s->world();
  const liquid::BodyId b = w.find_body("channel");
  ASSERT_TRUE(b.valid());
  const liquid::KindId dye = 1;
  double first_near = -1, first_far = -1;
  for (std::uint64_t i = 0; i < s->default_steps(); ++i) {
    run(*s, 1);
    const double t = w.time();
    if (first_near < 0 && w.sample_body(b, 60.5, 5.5).fractions[dye] > 1e-3) first_near = t;
    if (first_far < 0 && w.sample_body(b, 140.5, 5.5).fractions[dye] > 1e-3) first_far = t;
  }
  EXPECT_GT(first_near, 1.0);
  EXPECT_GT(first_far, first_near + 0.2);
  const liquid::Ledger l = w.ledger();
  liquid::testing::expect_exact_ledger(w);
  EXPECT_NEAR(liquid::to_cc(l.bodies[0].inflow_by_kind[dye]), 50.0, 1e-6);
  // Steady: the next second's outflow is the spring's 1000 cc/s within 2 %.
  const liquid::Quanta before = l.bodies[0].outflow;
  run(*s, 120);
  EXPECT_NEAR(liquid::to_cc(w.ledger().bodies[0].outflow - before), 1000.0, 20.0);
  std::printf("dye at x = 60 cm after %.3f s, at x = 140 cm after %.3f s\n", first_near, first_far);
}

TEST(Scenes, TheDamBreaksExactlyAndTheSameEveryTime) {
  auto a = make("dam", 1);
  auto b = make("dam", 1);
  const liquid::Quanta start = a->world().ledger().total.in_bodies;
  EXPECT_EQ(start, liquid::to_quanta(100.0 * 20.0 * 10.0));
  EXPECT_EQ(run(*a, a->default_steps()), run(*b, b->default_steps()));
  liquid::testing::expect_exact_ledger(a->world());
  EXPECT_EQ(a->world().ledger().total.in_bodies, start);  // a closed basin
  // Two seconds on, the surge has crossed the dry half, hit the far wall and come back.
  EXPECT_GT(a->world().sample_body(a->world().body_id(0), 199.5, 10.5).depth, 1.0);
  auto round = make("dam", 1, {{"round", "1"}, {"width", "200"}, {"cell", "4"}});
  run(*round, 60);
  liquid::testing::expect_exact_ledger(round->world());
}

TEST(Scenes, TheFlowScenesRefuseBadOptionsByName) {
  for (const auto& [scene, key, value] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"dam", "cell", "0"}, {"dam", "depth", "-1"}, {"dam", "round", "2"}, {"channel", "rate", "nan"},
           {"channel", "length", "5000"}, {"channel", "colour", "red"}, {"dam", "cell", "0.05"}}) {
    try {
      make(scene, 1, {{key, value}});
      ADD_FAILURE() << scene << " " << key << "=" << value << " accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_TRUE(what.find(key) != std::string::npos || what.find("1024 cells") != std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace pourlab::scenes
