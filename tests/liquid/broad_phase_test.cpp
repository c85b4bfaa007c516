// The catch grid updated for the vessels that moved (BroadPhase::update) is the grid built
// afresh from all the bounds (BroadPhase::build), cell for cell: the particle pass asks both
// the same questions, so anything else would move a result (docs/liquid.md, "Still vessels").
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "liquid/broad_phase.hpp"
#include "liquid/random.hpp"
#include "world_helpers.hpp"

namespace pourlab::liquid {
namespace {

/// A bench of `n` boxes 10 cm apart on a grid of rows of 8.
std::vector<VesselBounds> bench(std::size_t n) {
  std::vector<VesselBounds> b(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 c(10.0 * static_cast<double>(i % 8), 3.0, 10.0 * static_cast<double>(i / 8));
    b[i].lo = c - Vec3(3.1, 3.1, 3.1);
    b[i].hi = c + Vec3(3.1, 3.1, 3.1);
  }
  return b;
}

/// Moves vessel i: a swept sphere near where it is (a held jug), back to a box, or, now and
/// then, far beyond the others (the grid's layout moves) or onto another vessel.
void move(VesselBounds& b, Rng& rng) {
  const auto as_box = [&b] {
    b.sphere = false;
    b.centre = Vec3::Zero();
    b.radius = 0;
  };
  const double r = rng.uniform();
  const Vec3 c = 0.5 * (b.lo + b.hi) + Vec3(rng.uniform(-2, 2), rng.uniform(-1, 1), rng.uniform(-2, 2));
  if (r < 0.05) {
    const Vec3 far(rng.uniform(-200, 200), rng.uniform(-5, 30), rng.uniform(-200, 200));
    as_box();
    b.lo = far - Vec3::Constant(3.0);
    b.hi = far + Vec3::Constant(3.0);
  } else if (r < 0.6) {
    b.sphere = true;
    b.centre = c;
    b.radius = rng.uniform(2, 9);
    b.lo = c - Vec3::Constant(b.radius);
    b.hi = c + Vec3::Constant(b.radius);
  } else {
    as_box();
    const Vec3 half(rng.uniform(1, 4), rng.uniform(1, 4), rng.uniform(1, 4));
    b.lo = c - half;
    b.hi = c + half;
  }
}

TEST(BroadPhaseUpdate, IsTheGridBuiltAfreshCellForCell) {
  Rng rng(24);
  for (std::size_t n : {1u, 2u, 7u, 40u, 120u}) {
    std::vector<VesselBounds> bounds = bench(n);
    BroadPhase kept;
    kept.build(bounds);
    std::size_t moves = 0, relayouts = 0;
    for (int step = 0; step < 600; ++step) {
      // Mostly one vessel (the held jug, index 0 or one in the middle), sometimes several,
      // sometimes one asked about that did not change.
      std::vector<std::uint32_t> asked;
      const int k = rng.uniform() < 0.8 ? 1 : 1 + static_cast<int>(rng.uniform() * 4);
      for (int j = 0; j < k; ++j) {
        const auto v = static_cast<std::uint32_t>(rng.uniform() < 0.5 ? 0 : rng.uniform() * static_cast<double>(n));
        asked.push_back(std::min<std::uint32_t>(v, static_cast<std::uint32_t>(n - 1)));
      }
      std::sort(asked.begin(), asked.end());
      asked.erase(std::unique(asked.begin(), asked.end()), asked.end());
      bool changed = false;
      for (std::uint32_t v : asked) {
        if (rng.uniform() < 0.9) {
          move(bounds[v], rng);
          changed = true;
        }
      }
      const std::uint64_t before = kept.generation();
      kept.update(bounds, asked);
      BroadPhase fresh;
      fresh.build(bounds);
      ASSERT_TRUE(kept.same_grid(fresh)) << n << " vessels, step " << step;
      if (!changed) {
        ASSERT_EQ(kept.generation(), before) << "nothing changed: the grid stands";
      }
      moves += changed;
      relayouts += kept.slab_min() != fresh.slab_min();  // never (same_grid), counted for the message
      // The answers too, for paths through the moved vessels' cells and elsewhere.
      std::vector<int> a, b;
      for (int q = 0; q < 50; ++q) {
        const Vec3 p0(rng.uniform(-10, 90), rng.uniform(-2, 10), rng.uniform(-10, 10.0 * static_cast<double>(n / 8 + 1)));
        const Vec3 p1 = p0 + Vec3(rng.uniform(-3, 3), rng.uniform(-6, 1), rng.uniform(-3, 3));
        const Vec3 f0 = p0.cast<float>().cast<double>(), f1 = p1.cast<float>().cast<double>();
        kept.query(f0, f1, a);
        fresh.query(f0, f1, b);
        ASSERT_EQ(a, b) << n << " vessels, step " << step;
        const float x = static_cast<float>(f0.x()), z = static_cast<float>(f0.z());
        ASSERT_EQ(kept.column_clear(x, z), fresh.column_clear(x, z));
      }
    }
    EXPECT_GT(moves, 400u);
    EXPECT_EQ(relayouts, 0u);
  }
}

TEST(BroadPhaseUpdate, AVesselAddedOrRemovedLaysTheGridOutAgain) {
  std::vector<VesselBounds> bounds = bench(10);
  BroadPhase kept;
  kept.build(bounds);
  bounds.push_back(bench(11).back());
  kept.update(bounds, {});  // a size change: everything may differ
  BroadPhase fresh;
  fresh.build(bounds);
  EXPECT_TRUE(kept.same_grid(fresh));
  bounds.clear();
  kept.update(bounds, {});
  EXPECT_FALSE(kept.has_cells());
}

}  // namespace
}  // namespace pourlab::liquid
