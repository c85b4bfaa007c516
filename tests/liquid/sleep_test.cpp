// Still vessels sleep (issue 24, docs/liquid.md "Still vessels"): each stage visits only the
// vessels that can change. Every result must be bit for bit that of a world whose stages
// visit every vessel (WorldDef::sleep_still_vessels = false), and a sleeping vessel must wake
// for each thing that can change it: a particle arriving, a pose set, a vessel dipped into
// it, a tilt that makes it pour.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "geometry/geometry.hpp"
#include "liquid/liquid.hpp"
#include "liquid/random.hpp"
#include "liquid/vessel_set.hpp"
#include "world_helpers.hpp"

namespace pourlab::liquid {
namespace {

using testing::at;

WorldDef def(bool sleep) {
  WorldDef d = testing::audited();
  d.has_floor = true;
  d.sleep_still_vessels = sleep;
  return d;
}

/// A bench: 80 cups on a 10 x 8 grid 12 cm apart (more than the dip stage compares
/// pairwise), a pot of 4000 cc with a ladle above it, a held jug of 150 cc, a tap over the
/// first cup.
struct Bench {
  World world;
  std::vector<VesselId> cups;
  VesselId pot, ladle, jug;
  explicit Bench(bool sleep) : world(def(sleep)) {
    for (int i = 0; i < 80; ++i)
      cups.push_back(testing::add_vessel(world, "cylinder:r=3,h=6,wall=0.2", at(12.0 * (i % 10), 3, 12.0 * (i / 10)),
                                         "cup" + std::to_string(i)));
    pot = testing::add_vessel(world, "cylinder:r=10,h=20", at(-40, 10, 0), "pot", {4000});
    VesselDef l = testing::vessel_def("cylinder:r=3,h=8", at(-40, 40, 0), "ladle");
    l.held = true;
    ladle = world.add_vessel(l);
    VesselDef j = testing::vessel_def("cylinder:r=4,h=10,wall=0.3", at(-20, 30, 60), "jug", {150});
    j.held = true;
    jug = world.add_vessel(j);
    testing::add_tap(world, Vec3(0, 40, 0), 30.0, 0.5);
  }
};

/// The motions of the bench at step s (the same calls to both worlds).
void drive(Bench& b, int s) {
  World& w = b.world;
  if (s >= 40 && s < 100) {
    // The jug sweeps at 10 m/s (8.3 cm a step) through the stream and over the cups.
    const double x = -30.0 + 1000.0 * (s - 40) / 120.0;
    w.set_pose(b.jug, at(std::fmod(x + 30.0, 150.0) - 30.0, 12, 0));
  } else if (s >= 100 && s < 160) {
    // Then over cup 15 and tilted to pour into it.
    w.set_pose(b.jug, at(60, 16, 12, 0, 0.04 * (s - 100)));
  } else if (s == 160) {
    w.set_pose(b.jug, at(60, 16, 12));
  }
  if (s >= 60 && s < 260) {
    // The ladle goes down into the pot, under the surface, and up out of it (a skim).
    const double t = (s - 60) / 200.0;
    w.set_pose(b.ladle, at(-40, 40.0 - 34.0 * std::sin(M_PI * t), 0));
  }
  if (s == 120) w.set_pose(b.cups[40], w.vessel(b.cups[40]).pose);  // set where it is
  if (s == 130) w.set_pose(b.cups[41], at(12.0 * 1 + 1.0, 3, 12.0 * 4));  // a cup nudged
  if (s == 200) w.emit_particle(Vec3(12.0 * 3, 20, 12.0 * 2), Vec3(0, -1000, 0));  // 10 m/s into cup 23
  if (s == 210) w.set_tap(w.tap_id(0), false);
}

void expect_same_events(const std::vector<Event>& a, const std::vector<Event>& b, int s) {
  ASSERT_EQ(a.size(), b.size()) << "step " << s;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].type, b[i].type) << "step " << s << " event " << i;
    EXPECT_EQ(a[i].vessel, b[i].vessel) << "step " << s << " event " << i;
    EXPECT_EQ(a[i].other, b[i].other) << "step " << s << " event " << i;
    EXPECT_EQ(a[i].volume_cc, b[i].volume_cc) << "step " << s << " event " << i;
    EXPECT_EQ(a[i].step, b[i].step) << "step " << s << " event " << i;
  }
}

TEST(Sleep, ABenchStepsBitForBitAsOneWhoseStagesVisitEveryVessel) {
  Bench asleep(true), awake(false);
  std::size_t events = 0, dipped = 0, inflow = 0;
  for (int s = 0; s < 320; ++s) {
    drive(asleep, s);
    drive(awake, s);
    // The game's frames: advance() with uneven frame times, in sub-steps.
    const double frame = (s % 3 == 0) ? 1.0 / 60.0 : 1.0 / 120.0;
    asleep.world.advance(frame);
    awake.world.advance(frame);
    ASSERT_EQ(asleep.world.state_hash(), awake.world.state_hash()) << "step " << s;
    const std::vector<Event> ea = asleep.world.take_events(), eb = awake.world.take_events();
    expect_same_events(ea, eb, s);
    events += ea.size();
    for (const Event& e : ea) {
      dipped += e.type == EventType::dipped;
      inflow += e.type == EventType::inflow;
    }
    if (s % 40 == 0)
      for (std::size_t v = 0; v < asleep.world.vessel_count(); ++v) {
        const VesselState x = asleep.world.vessel(asleep.world.vessel_id(v));
        const VesselState y = awake.world.vessel(awake.world.vessel_id(v));
        EXPECT_EQ(x.level, y.level) << x.name << " step " << s;
        EXPECT_EQ(x.displaced_cc, y.displaced_cc) << x.name << " step " << s;
        EXPECT_EQ(x.capacity_cc, y.capacity_cc) << x.name << " step " << s;
      }
  }
  // The scene did what it is for: the tap filled cup 0, the jug poured, the ladle dipped.
  EXPECT_GT(asleep.world.vessel(asleep.cups[0]).volume_cc, 10.0);
  EXPECT_LT(asleep.world.vessel(asleep.jug).volume_cc, 150.0);
  EXPECT_GT(events, 100u);
  EXPECT_GE(dipped, 1u);
  EXPECT_GT(inflow, 0u);
  EXPECT_GT(asleep.world.vessel(asleep.ladle).volume_cc, 50.0);
  testing::expect_exact_ledger(asleep.world);
}

/// The stages walk these sets in index order, so that a vessel left out is the only
/// difference from a pass over every vessel: sorted() is the members ascending, whether it
/// sorts them or reads its flags (many members of few vessels), through adds in any order,
/// keep_if and clear.
TEST(Sleep, AVesselSetWalksItsMembersAscending) {
  Rng rng(3);
  for (std::size_t n : {1u, 7u, 100u, 1000u}) {
    VesselSet set;
    set.resize(n);
    std::set<std::uint32_t> model;
    for (int round = 0; round < 300; ++round) {
      const double r = rng.uniform();
      const int adds = r < 0.3 ? 1 : r < 0.6 ? static_cast<int>(n / 4 + 1) : static_cast<int>(n);
      for (int a = 0; a < adds; ++a) {
        const auto i = static_cast<std::uint32_t>(std::min<double>(rng.uniform() * static_cast<double>(n), static_cast<double>(n - 1)));
        set.add(i);
        model.insert(i);
      }
      if (rng.uniform() < 0.3) {
        set.keep_if([](std::uint32_t i) { return i % 3 != 0; });
        std::erase_if(model, [](std::uint32_t i) { return i % 3 == 0; });
      }
      const std::vector<std::uint32_t> want(model.begin(), model.end());
      ASSERT_EQ(set.sorted(), want) << n << " vessels, round " << round;
      for (std::uint32_t i = 0; i < n; ++i) ASSERT_EQ(set.contains(i), model.count(i) == 1);
      if (rng.uniform() < 0.2) {
        set.clear();
        model.clear();
      }
    }
  }
}

/// Rain over a bench of cups with a held jug carried slowly through it, low among the cups:
/// only the jug's cells of the catch grid are made again each step (BroadPhase::update), and
/// the rain beside the jug's old and new places must be sorted into the columns exactly as
/// against a grid built afresh (the never-sleeping world builds it whole).
TEST(Sleep, AJugCarriedThroughRainAmongStillCupsStepsBitForBit) {
  const auto make = [](bool sleep) {
    World w(def(sleep));
    for (int i = 0; i < 36; ++i)
      testing::add_vessel(w, "cylinder:r=3,h=6,wall=0.2", at(10.0 * (i % 6), 3, 10.0 * (i / 6)), "cup" + std::to_string(i));
    VesselDef j = testing::vessel_def("cylinder:r=4,h=10,wall=0.3", at(-10, 14, 25), "jug", {100});
    j.held = true;
    w.add_vessel(j);
    testing::add_tap(w, Vec3(25, 40, 25), 400.0, 30.0);  // rain over the whole bench
    return w;
  };
  World asleep = make(true), awake = make(false);
  const VesselId jug = asleep.find_vessel("jug");
  std::size_t columns = 0;
  for (int s = 0; s < 300; ++s) {
    // 0.8 cm a step along the rows, between them and over the cups, now and then standing.
    const double x = -10.0 + 0.8 * (s % 100), z = 25.0 + 12.0 * std::sin(0.05 * s);
    if (s % 50 < 40) {
      asleep.set_pose(jug, at(x, 14, z));
      awake.set_pose(jug, at(x, 14, z));
    }
    asleep.step();
    awake.step();
    ASSERT_EQ(asleep.state_hash(), awake.state_hash()) << "step " << s;
    expect_same_events(asleep.take_events(), awake.take_events(), s);
    columns += asleep.last_step_stats().columns;
  }
  EXPECT_GT(columns, 1000u);  // the rain beside the cups falls as columns
  testing::expect_exact_ledger(asleep);
}

/// A cup left alone for 200 steps (asleep), then something happens to it; the same in a
/// world that never sleeps. Returns the two worlds after `after` more steps.
struct Pair {
  World asleep{def(true)}, awake{def(false)};
  template <class F>
  void both(F&& f) {
    f(asleep);
    f(awake);
  }
  void steps(int n) {
    for (int i = 0; i < n; ++i) {
      asleep.step();
      awake.step();
      ASSERT_EQ(asleep.state_hash(), awake.state_hash()) << "step " << asleep.step_count();
    }
  }
};

TEST(Sleep, ASleepingCupCatchesAParticleAt10MetresASecond) {
  Pair p;
  VesselId cup;
  p.both([&](World& w) { cup = testing::add_vessel(w, "cylinder:r=3,h=6,wall=0.2", at(0, 3, 0), "cup"); });
  p.steps(200);
  // 30 cm above the rim, 10 m/s down: 8.3 cm a step, through the mouth in one step.
  p.both([&](World& w) { w.emit_particle(Vec3(0.5, 36, 0.5), Vec3(0, -1000, 0)); });
  p.steps(10);
  const double one = to_cc(p.asleep.quanta_per_particle());
  EXPECT_DOUBLE_EQ(p.asleep.vessel(cup).volume_cc, one);
  EXPECT_EQ(p.asleep.particles().size(), 0u);
  EXPECT_EQ(p.asleep.vessel(cup).level, p.awake.vessel(cup).level);
}

TEST(Sleep, ASleepingCupWakesWhenItsPoseIsSet) {
  Pair p;
  VesselId cup;
  p.both([&](World& w) {
    cup = testing::add_vessel(w, "cylinder:r=3,h=6,wall=0.2", at(0, 3, 0), "cup");
    testing::add_tap(w, Vec3(20, 30, 0), 20.0, 0.3);
  });
  p.steps(100);
  EXPECT_EQ(p.asleep.vessel(cup).volume_cc, 0.0);  // the stream falls 20 cm away
  p.both([&](World& w) { w.set_pose(cup, at(20, 3, 0)); });  // moved under the stream
  p.steps(120);
  EXPECT_EQ(p.asleep.vessel(cup).pose.position.x(), 20.0);
  EXPECT_GT(p.asleep.vessel(cup).volume_cc, 5.0);
}

TEST(Sleep, ASleepingPotWakesWhenACupIsDippedIntoIt) {
  Pair p;
  VesselId pot, cup;
  p.both([&](World& w) {
    pot = testing::add_vessel(w, "cylinder:r=10,h=20", at(0, 10, 0), "pot", {M_PI * 100 * 15});
    VesselDef c = testing::vessel_def("cylinder:r=3,h=8", at(0, 40, 0), "cup");
    c.held = true;
    cup = w.add_vessel(c);
  });
  p.steps(100);
  const double level_before = p.asleep.vessel(pot).level;
  p.both([&](World& w) { w.set_pose(cup, at(0, 8, 0)); });  // its rim under the surface
  p.steps(30);
  EXPECT_TRUE(p.asleep.vessel(cup).dipped);
  EXPECT_GT(p.asleep.vessel(cup).volume_cc, 50.0);  // liquid flowed in
  EXPECT_NE(p.asleep.vessel(pot).level, level_before);
  EXPECT_EQ(p.asleep.vessel(pot).level, p.awake.vessel(pot).level);
  p.both([&](World& w) { w.set_pose(cup, at(0, 40, 0)); });  // lifted out with what it holds
  p.steps(30);
  EXPECT_FALSE(p.asleep.vessel(cup).dipped);
  EXPECT_EQ(p.asleep.vessel(pot).displaced_cc, 0.0);
  EXPECT_GT(p.asleep.vessel(cup).volume_cc, 50.0);
}

TEST(Sleep, ASleepingFullCupPoursWhenTilted) {
  Pair p;
  VesselId cup;
  p.both([&](World& w) {
    cup = testing::add_vessel(w, "cylinder:r=3,h=6,wall=0.2", at(0, 13, 0), "cup", {150});
  });
  p.steps(100);
  const double full = p.asleep.vessel(cup).volume_cc;
  p.both([&](World& w) { w.set_pose(cup, at(0, 13, 0, 0, 1.2)); });
  p.steps(60);
  EXPECT_LT(p.asleep.vessel(cup).volume_cc, full - 30.0);
  EXPECT_EQ(p.asleep.vessel(cup).volume_cc, p.awake.vessel(cup).volume_cc);
}

TEST(Sleep, VesselsAddedToASleepingWorldTakePartAtOnce) {
  Pair p;
  p.both([&](World& w) {
    for (int i = 0; i < 70; ++i) testing::add_vessel(w, "cylinder:r=3,h=6", at(10.0 * i, 3, 0), "cup" + std::to_string(i));
  });
  p.steps(50);
  VesselId pot, inner;
  p.both([&](World& w) {
    pot = testing::add_vessel(w, "cylinder:r=10,h=20", at(0, 10, 50), "pot", {2000});
    inner = testing::add_vessel(w, "cylinder:r=3,h=8", at(0, 8, 50), "inner");
  });
  p.steps(30);
  EXPECT_TRUE(p.asleep.vessel(inner).dipped);
  EXPECT_EQ(p.asleep.vessel(inner).dipped_into, pot);
  EXPECT_GT(p.asleep.vessel(pot).displaced_cc, 0.0);
}

}  // namespace
}  // namespace pourlab::liquid
