// Taps (run_taps.cpp): the nozzle's points are uniform over its disc, and a world's k-th
// birth gets the same point whatever the step or the rate (common random numbers).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "liquid/liquid.hpp"
#include "world_helpers.hpp"

namespace pourlab::liquid {
namespace {

/// A world whose tap points straight down from high up (nothing lands for a second), so
/// each particle's x and z are those of its nozzle point: the tap's centre plus radius r
/// times the point, whatever its moment of birth.
World straight_tap(double dt, double rate_cc_s, double radius) {
  WorldDef d = default_world_def();
  d.dt = dt;
  d.seed = 42;
  World w(d);
  w.add_tap(testing::tap_def(Vec3(0, 1000, 0), rate_cc_s, radius));
  return w;
}

std::vector<std::pair<float, float>> nozzle_points(const World& w) {
  const ParticleView p = w.particles();
  std::vector<std::pair<float, float>> out;
  for (std::size_t i = 0; i < p.size(); ++i) out.emplace_back(p.x[i], p.z[i]);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Taps, NozzlePointsAreUniformOverTheDisc) {
  const double r = 2.0;
  World w = straight_tap(1.0 / 120, 2400.0, r);  // 200 particles a step
  for (int step = 0; step < 60; ++step) w.step();
  const auto points = nozzle_points(w);
  ASSERT_EQ(points.size(), 12000u);
  double mx = 0, mz = 0;
  std::size_t inner = 0, quadrant[4] = {0, 0, 0, 0};
  for (const auto& [x, z] : points) {
    const double rho2 = static_cast<double>(x) * x + static_cast<double>(z) * z;
    ASSERT_LE(rho2, r * r * (1 + 1e-6)) << x << " " << z;
    mx += x;
    mz += z;
    inner += rho2 < r * r / 2;  // half the disc's area
    ++quadrant[(x < 0 ? 1 : 0) + (z < 0 ? 2 : 0)];
  }
  const double n = static_cast<double>(points.size());
  // Each within about four standard errors.
  EXPECT_NEAR(mx / n, 0.0, 4 * r / 2 / std::sqrt(n));
  EXPECT_NEAR(mz / n, 0.0, 4 * r / 2 / std::sqrt(n));
  EXPECT_NEAR(static_cast<double>(inner) / n, 0.5, 4 * 0.5 / std::sqrt(n));
  for (std::size_t q : quadrant) EXPECT_NEAR(static_cast<double>(q) / n, 0.25, 4 * 0.43 / std::sqrt(n));
}

TEST(Taps, TheKthBirthGetsTheKthNozzlePointAtAnyStepAndRate) {
  // 120 particles a second: one a step at dt = 1/120, one every other step at 1/240, two a
  // step at 1/120 with twice the rate for half the time.
  World one = straight_tap(1.0 / 120, 12.0, 1.0), half = straight_tap(1.0 / 240, 12.0, 1.0),
        two = straight_tap(1.0 / 120, 24.0, 1.0);
  for (int step = 0; step < 120; ++step) one.step();
  for (int step = 0; step < 240; ++step) half.step();
  for (int step = 0; step < 60; ++step) two.step();
  ASSERT_EQ(one.particles().size(), 120u);
  ASSERT_EQ(half.particles().size(), 120u);
  ASSERT_EQ(two.particles().size(), 120u);
  EXPECT_EQ(nozzle_points(one), nozzle_points(half));
  EXPECT_EQ(nozzle_points(one), nozzle_points(two));
  // And another seed draws other points.
  WorldDef d = default_world_def();
  d.seed = 43;
  World other(d);
  other.add_tap(testing::tap_def(Vec3(0, 1000, 0), 12.0, 1.0));
  for (int step = 0; step < 120; ++step) other.step();
  EXPECT_NE(nozzle_points(one), nozzle_points(other));
}

}  // namespace
}  // namespace pourlab::liquid
