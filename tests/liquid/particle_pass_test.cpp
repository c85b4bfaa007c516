// The particle pass (particle_pass.cpp, move_particles.cpp): the SSE2 marks agree with the
// scalar rule, and swap-remove moves every particle exactly once however many leave.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <initializer_list>
#include <cstdint>
#include <vector>

#include "geometry/geometry.hpp"
#include "liquid/broad_phase.hpp"
#include "liquid/liquid.hpp"
#include "liquid/move_particles.hpp"
#include "liquid/random.hpp"
#include "world_helpers.hpp"

namespace pourlab::liquid {
namespace {

using testing::at;

bool scalar_near(float y0, float y1, const NearTest& n) {
  return (std::min(y0, y1) <= n.hi && std::max(y0, y1) >= n.lo) || y1 < n.low;
}

TEST(MarkNear, AgreesWithTheScalarRuleForEveryBlockLength) {
  const NearTest n{2.0f, 6.0f, 0.5f};
  Rng rng(7);
  // Heights around the slab's and the floor's edges, exactly on them too.
  const std::array<float, 6> edges = {n.lo, n.hi, n.low, 0.0f, 3.0f, 10.0f};
  for (std::size_t m : std::initializer_list<std::size_t>{0, 1, 3, 4, 63, 64, 65, 127, 130, 2048, kPassBlock}) {
    std::vector<float> prev(m), cur(m), cur2(m), prev2(m);
    for (std::size_t i = 0; i < m; ++i) {
      const auto pick = [&] {
        return rng.uniform() < 0.3 ? edges[static_cast<std::size_t>(rng.uniform() * 6)]
                                   : static_cast<float>(rng.uniform(-2.0, 12.0));
      };
      prev[i] = pick();
      cur[i] = pick();
    }
    std::vector<std::uint64_t> mask(mark_words(m) + 1, ~std::uint64_t{0});
    mark_near(prev.data(), cur.data(), m, n, mask.data());
    for (std::size_t i = 0; i < m; ++i)
      EXPECT_EQ((mask[i / 64] >> (i % 64)) & 1u, scalar_near(prev[i], cur[i], n) ? 1u : 0u) << m << " " << i;
    for (std::size_t i = m; i < 64 * mark_words(m); ++i) EXPECT_EQ((mask[i / 64] >> (i % 64)) & 1u, 0u) << m;
    EXPECT_EQ(mask[mark_words(m)], ~std::uint64_t{0}) << "wrote past the block's words";

    // The fused move gives the same positions, bit for bit, and the marks of the moved step.
    const float a = -0.068125f;
    cur2 = cur;
    prev2 = prev;
    std::vector<float> cur3 = cur, prev3 = prev;
    verlet_block(cur2.data(), prev2.data(), m, a);
    std::vector<std::uint64_t> fused(mark_words(m));
    verlet_mark_near(cur3.data(), prev3.data(), m, a, n, fused.data());
    mark_near(prev2.data(), cur2.data(), m, n, mask.data());
    for (std::size_t i = 0; i < m; ++i) {
      EXPECT_EQ(cur3[i], cur2[i]);
      EXPECT_EQ(prev3[i], prev2[i]);
      EXPECT_EQ(cur2[i], 2.0f * cur[i] - prev[i] + a);
    }
    for (std::size_t k = 0; k < mark_words(m); ++k) EXPECT_EQ(fused[k], mask[k]) << m;

    // The columns' move: the same positions, and marks for the landings alone.
    std::vector<float> cur4 = cur, prev4 = prev;
    std::vector<std::uint64_t> below(mark_words(m) + 1, ~std::uint64_t{0});
    verlet_mark_below(cur4.data(), prev4.data(), m, a, n.low, below.data());
    std::size_t landings = 0;
    for (std::size_t i = 0; i < m; ++i) {
      EXPECT_EQ(cur4[i], cur2[i]);
      EXPECT_EQ(prev4[i], prev2[i]);
      const bool bit = ((below[i / 64] >> (i % 64)) & 1u) != 0;
      EXPECT_EQ(bit, cur2[i] < n.low) << m << " " << i;
      landings += bit;
    }
    for (std::size_t i = m; i < 64 * mark_words(m); ++i) EXPECT_EQ((below[i / 64] >> (i % 64)) & 1u, 0u) << m;
    EXPECT_EQ(below[mark_words(m)], ~std::uint64_t{0}) << "wrote past the block's words";
    if (m >= 64) {
      EXPECT_GT(landings, 0u) << m;
    }
  }
}

TEST(CellFilter, FourAtOnceAgreesWithOneAtATime) {
  Rng rng(5);
  for (int round = 0; round < 20; ++round) {
    const std::vector<VesselBounds> bounds = testing::scattered_boxes(rng);
    BroadPhase broad;
    broad.build(bounds);
    ASSERT_TRUE(broad.has_cells());
    // Paths inside the grid, beyond it, within one cell and across several, and exactly on
    // the boxes' faces.
    constexpr std::size_t n = 4000;
    std::vector<float> a[6];
    for (auto& v : a) v.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double r = rng.uniform();
      const Vec3 p0(rng.uniform(-40, 40), rng.uniform(-2, 12), rng.uniform(-40, 40));
      Vec3 d(rng.uniform(-1, 1), rng.uniform(-3, 1), rng.uniform(-1, 1));
      if (r < 0.3) d.x() = d.z() = 0;  // straight down
      Vec3 p1 = p0 + d * (r < 0.9 ? 1.0 : 20.0);
      if (r > 0.95) p1.x() = static_cast<double>(static_cast<float>(bounds[0].hi.x()));  // on a face
      for (int k = 0; k < 3; ++k) {
        a[k][i] = static_cast<float>(p0[k]);
        a[3 + k][i] = static_cast<float>(p1[k]);
      }
    }
    std::vector<std::uint32_t> j(n);
    for (std::size_t i = 0; i < n; ++i) j[i] = static_cast<std::uint32_t>((i * 2654435761u) % n);  // scattered
    std::size_t touching = 0;
    for (std::size_t g = 0; g + 4 <= n; g += 4) {
      const unsigned four = broad.cell_may_touch4(a[0].data(), a[1].data(), a[2].data(), a[3].data(), a[4].data(),
                                                  a[5].data(), j.data() + g);
      for (int k = 0; k < 4; ++k) {
        const std::uint32_t i = j[g + static_cast<std::size_t>(k)];
        const bool one = broad.cell_may_touch(a[0][i], a[1][i], a[2][i], a[3][i], a[4][i], a[5][i]);
        ASSERT_EQ(((four >> k) & 1u) != 0, one) << "round " << round << " path " << i;
        touching += one;
      }
    }
    EXPECT_GT(touching, 0u);
    EXPECT_LT(touching, n);
  }
}

/// Drops spread over 20 cm above a floor, many landing in each step: every block of the
/// pass (kPassBlock slots) has removals, the top one too, so holes are filled from its own slots.
std::vector<std::array<float, 3>> drop_positions(std::size_t count, Rng& rng) {
  std::vector<std::array<float, 3>> out(count);
  for (auto& p : out)
    p = {static_cast<float>(rng.uniform(-10.0, 10.0)), static_cast<float>(rng.uniform(0.01, 20.0)),
         static_cast<float>(rng.uniform(-10.0, 10.0))};
  return out;
}

World floor_world(bool with_cup) {
  WorldDef d = testing::audited();
  d.has_floor = true;
  d.floor_height = 0.0;
  World w(d);
  if (with_cup) testing::add_vessel(w, "cylinder:r=4,h=6", at(0, 0, 0));
  return w;
}

std::vector<std::array<float, 3>> sorted_positions(const World& w) {
  const ParticleView p = w.particles();
  std::vector<std::array<float, 3>> out;
  for (std::size_t i = 0; i < p.size(); ++i) out.push_back({p.x[i], p.y[i], p.z[i]});
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ParticlePass, SwapRemoveMovesEveryParticleOnceHoweverManyLeave) {
  for (const bool with_cup : {false, true}) {
    Rng rng(11);
    const auto drops = drop_positions(kPassBlock + 3000, rng);
    World all = floor_world(with_cup);
    for (const auto& d : drops) all.emit_particle(Vec3(d[0], d[1], d[2]), Vec3(0, -50, 0));
    // Each drop alone in its own world: what the pass must do to it in the crowd.
    std::vector<World> alone;
    alone.reserve(drops.size());
    for (const auto& d : drops) {
      alone.push_back(floor_world(with_cup));
      alone.back().emit_particle(Vec3(d[0], d[1], d[2]), Vec3(0, -50, 0));
    }
    for (int step = 1; step <= 30; ++step) {
      all.step();
      std::vector<std::array<float, 3>> expected;
      for (World& w : alone) {
        w.step();
        const ParticleView p = w.particles();
        if (p.size() == 1) expected.push_back({p.x[0], p.y[0], p.z[0]});
      }
      std::sort(expected.begin(), expected.end());
      ASSERT_EQ(sorted_positions(all), expected) << "step " << step << (with_cup ? " with a cup" : "");
    }
    EXPECT_LT(all.particles().size(), drops.size() / 4);  // most have landed: the case was tested
    testing::expect_exact_ledger(all);
  }
}

}  // namespace
}  // namespace pourlab::liquid
