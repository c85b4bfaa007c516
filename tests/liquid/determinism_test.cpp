// Same inputs and seed => same state hash; the world is a value (a copy continues alike).
#include <gtest/gtest.h>

#include "liquid/liquid.hpp"
#include "test_box.hpp"
#include "world_helpers.hpp"

namespace pourlab::liquid {
namespace {

using testing::at;

World make_world(std::uint64_t seed) {
  WorldDef d = default_world_def();
  d.seed = seed;
  d.spread = 0.01;
  d.has_floor = true;
  World w(d);
  testing::add_vessel(w, testing::test_box(8, 8, 8), at(0, 4, 0), "cup");
  testing::add_tap(w, Vec3(2, 25, 0), 40, 3);
  return w;
}

void drive(World& w, int steps) {
  const VesselId cup = w.find_vessel("cup");
  for (int i = 0; i < steps; ++i) {
    w.set_pose(cup, at(0.01 * (i % 300), 4, 0));
    w.step();
  }
}

TEST(Determinism, SameSeedSameHash) {
  World a = make_world(7), b = make_world(7);
  drive(a, 500);
  drive(b, 500);
  EXPECT_EQ(a.state_hash(), b.state_hash());
  EXPECT_GT(a.particles().size(), 0u);
}

TEST(Determinism, DifferentSeedDifferentHash) {
  World a = make_world(7), b = make_world(8);
  drive(a, 100);
  drive(b, 100);
  EXPECT_NE(a.state_hash(), b.state_hash());
}

TEST(Determinism, SnapshotIsAValue) {
  World a = make_world(3);
  drive(a, 200);
  World snap = a;  // copy
  const std::uint64_t at_snap = a.state_hash();
  EXPECT_EQ(snap.state_hash(), at_snap);
  drive(a, 100);
  EXPECT_NE(a.state_hash(), at_snap);
  EXPECT_EQ(snap.state_hash(), at_snap);  // untouched by stepping the original
  drive(snap, 100);
  EXPECT_EQ(snap.state_hash(), a.state_hash());
}

TEST(Determinism, HashChangesWithAParticle) {
  World a = make_world(3), b = make_world(3);
  b.emit_particle(Vec3(100, 100, 100), Vec3::Zero());
  EXPECT_NE(a.state_hash(), b.state_hash());
}

}  // namespace
}  // namespace pourlab::liquid
