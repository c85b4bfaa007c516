// The columns (column_particles.cpp): particles falling straight down beside every vessel
// move by their heights alone. The shortcut must not change the motion: a world with it
// and one without (WorldDef::vertical_columns) hold the same particles, bit for bit, and
// the same ledger and contents after every step, while cups stand beside a stream, one is
// carried under it, taps slant and particles start on the axes (x or z exactly 0).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <tuple>
#include <vector>

#include "geometry/geometry.hpp"
#include "liquid/broad_phase.hpp"
#include "liquid/liquid.hpp"
#include "liquid/random.hpp"
#include "world_helpers.hpp"

namespace pourlab::liquid {
namespace {

using testing::at;
using testing::scattered_boxes;

using ParticleBits = std::tuple<std::uint32_t, std::uint32_t, std::uint32_t, KindId, Quanta>;

std::uint32_t bits(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

/// The particles as a sorted list of exact states: the two worlds keep them in different
/// slots.
std::vector<ParticleBits> sorted_particles(const World& w) {
  const ParticleView p = w.particles();
  std::vector<ParticleBits> out;
  out.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    out.emplace_back(bits(p.x[i]), bits(p.y[i]), bits(p.z[i]), p.kind[i], p.quanta[i]);
  std::sort(out.begin(), out.end());
  return out;
}

World stream_world(bool columns) {
  WorldDef d = testing::audited();
  d.vertical_columns = columns;
  d.has_floor = true;
  d.floor_height = 0.0;
  d.kinds.push_back(LiquidKind{});
  World w(d);
  const auto cup = geometry::parse_shape("cylinder:r=3,h=6");
  const VesselDef still = testing::vessel_def(cup, at(-6, 3, 0), "still");
  w.add_vessel(still);
  VesselDef carried = still;
  carried.name = "carried";
  carried.pose = at(25, 3, 0);
  w.add_vessel(carried);
  TapDef rain = testing::tap_def(Vec3(0, 40, 0), 300.0, 9.0);
  rain.name = "rain";
  w.add_tap(rain);
  TapDef slant = rain;
  slant.name = "slant";
  slant.position = Vec3(-20, 30, 4);
  slant.direction = Vec3(0.4, -1, 0);
  slant.speed = 50.0;
  slant.radius = 1.0;
  slant.rate_cc_s = 40.0;
  slant.kind = 1;
  w.add_tap(slant);
  // On the axes: a zero may change sign under Verlet, so these must take the general pass.
  w.emit_particle(Vec3(0.0, 30.0, 5.0), Vec3::Zero());
  w.emit_particle(Vec3(-0.0, 25.0, -0.0), Vec3::Zero());
  w.emit_particle(Vec3(4.0, 20.0, 0.0), Vec3::Zero(), 1);
  return w;
}

TEST(Columns, SameParticlesLedgerAndContentsAsTheGeneralPassEveryStep) {
  World on = stream_world(true), off = stream_world(false);
  std::size_t most_columns = 0;
  for (int step = 0; step < 360; ++step) {
    if (step >= 90 && step < 150) {
      // The second cup is carried under the stream (the grid changes every step), then
      // stands there.
      const Pose p = at(25.0 - 19.0 * (step - 89) / 60.0, 3, 0);
      on.set_pose(on.vessel_id(1), p);
      off.set_pose(off.vessel_id(1), p);
    }
    if (step == 200) {  // one more particle beside everything, from outside a step
      on.emit_particle(Vec3(12.0, 30.0, 12.0), Vec3::Zero());
      off.emit_particle(Vec3(12.0, 30.0, 12.0), Vec3::Zero());
    }
    on.step();
    off.step();
    ASSERT_EQ(off.last_step_stats().columns, 0u);
    most_columns = std::max(most_columns, on.last_step_stats().columns);
    ASSERT_EQ(on.last_step_stats().caught, off.last_step_stats().caught) << "step " << step;
    ASSERT_EQ(on.last_step_stats().removed, off.last_step_stats().removed) << "step " << step;
    for (std::size_t v = 0; v < 2; ++v)
      for (KindId k = 0; k < 2; ++k)
        ASSERT_EQ(on.vessel_quanta(on.vessel_id(v), k), off.vessel_quanta(off.vessel_id(v), k))
            << "vessel " << v << " kind " << k << " step " << step;
    const Ledger a = on.ledger(), b = off.ledger();
    for (std::size_t k = 0; k < a.kinds.size(); ++k) {
      ASSERT_EQ(a.kinds[k].in_flight, b.kinds[k].in_flight) << step;
      ASSERT_EQ(a.kinds[k].spilled, b.kinds[k].spilled) << step;
      ASSERT_EQ(a.kinds[k].drained, b.kinds[k].drained) << step;
    }
    ASSERT_EQ(sorted_particles(on), sorted_particles(off)) << "step " << step;
  }
  // The stream beside the cups did take the shortcut: most of it.
  EXPECT_GT(most_columns, on.particles().size() / 2);
  EXPECT_GT(on.vessel(on.vessel_id(1)).volume_cc, 1.0) << "the carried cup never caught from the stream";
}

TEST(Columns, NoneWithSpreadOrSidewaysGravity) {
  for (int variant = 0; variant < 2; ++variant) {
    WorldDef d = default_world_def();
    if (variant == 0) d.spread = 0.01;
    if (variant == 1) d.gravity = Vec3(1.0, -981.0, 0.0);
    World w(d);
    w.add_tap(default_tap_def());
    for (int i = 0; i < 30; ++i) w.step();
    EXPECT_GT(w.particles().size(), 0u);
    EXPECT_EQ(w.last_step_stats().columns, 0u) << variant;
  }
  World w;
  w.add_tap(default_tap_def());
  for (int i = 0; i < 30; ++i) w.step();
  EXPECT_EQ(w.last_step_stats().columns, w.particles().size() - w.last_step_stats().emitted)
      << "a straight stream with no vessel: every particle moved but the newborn is a column";
}

TEST(Columns, AClearColumnMeetsNoVesselAtAnyHeight) {
  Rng rng(3);
  for (int round = 0; round < 20; ++round) {
    const std::vector<VesselBounds> bounds = scattered_boxes(rng);
    BroadPhase broad;
    broad.build(bounds);
    std::size_t clear = 0;
    std::array<float, 4> xs{}, zs{};
    for (int k = 0; k < 20000; ++k) {
      auto x = static_cast<float>(rng.uniform(-40, 40)), z = static_cast<float>(rng.uniform(-40, 40));
      const VesselBounds& b = bounds[static_cast<std::size_t>(k) % bounds.size()];
      if (k % 16 == 1) x = std::nextafter(static_cast<float>(b.hi.x()), 100.0f);  // at a face, either side
      if (k % 16 == 2) z = static_cast<float>(b.lo.z());
      // Four at once gives each point's answer (the other three lanes hold earlier points).
      xs[static_cast<std::size_t>(k % 4)] = x;
      zs[static_cast<std::size_t>(k % 4)] = z;
      const unsigned four = broad.column_clear4(xs.data(), zs.data());
      for (std::size_t lane = 0; lane < 4; ++lane)
        ASSERT_EQ((four >> lane & 1u) != 0, broad.column_clear(xs[lane], zs[lane])) << xs[lane] << " " << zs[lane];
      if (!broad.column_clear(x, z)) continue;
      ++clear;
      const auto y0 = static_cast<float>(rng.uniform(-5, 15));
      const auto y1 = y0 - static_cast<float>(rng.uniform(0, 20));
      ASSERT_FALSE(broad.may_touch(x, y0, z, x, y1, z)) << x << " " << z << " round " << round;
      ASSERT_FALSE(broad.cell_may_touch(x, y0, z, x, y1, z)) << x << " " << z << " round " << round;
    }
    EXPECT_GT(clear, 1000u);  // the case was tested
  }
  const BroadPhase none;  // no vessels: every column is clear
  const std::array<float, 4> xs{1, -2, 3, 4}, zs{5, 6, -7, 8};
  EXPECT_EQ(none.column_clear4(xs.data(), zs.data()), 0xfu);
}

TEST(Columns, TheGridAndItsGenerationStayWhileNoVesselsBoundsChange) {
  Rng rng(9);
  std::vector<VesselBounds> bounds = scattered_boxes(rng);
  BroadPhase broad;
  broad.build(bounds);
  const std::uint64_t g = broad.generation();
  // A still vessel's bounds are a box: the sphere's fields are not part of them, whatever
  // they hold (left unset, they once rebuilt the grid and re-sorted every column at random).
  for (VesselBounds& b : bounds) {
    b.centre = Vec3(rng.uniform(), rng.uniform(), rng.uniform());
    b.radius = rng.uniform();
  }
  broad.build(bounds);
  EXPECT_EQ(broad.generation(), g);
  bounds[0].hi.x() += 1e-6;
  broad.build(bounds);
  EXPECT_EQ(broad.generation(), g + 1);
  bounds[0].sphere = true;
  broad.build(bounds);
  EXPECT_EQ(broad.generation(), g + 2);
  bounds[0].radius += 0.5;  // a moving vessel's sphere does count
  broad.build(bounds);
  EXPECT_EQ(broad.generation(), g + 3);
}

}  // namespace
}  // namespace pourlab::liquid
