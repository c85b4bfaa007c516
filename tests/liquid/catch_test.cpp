// Catching (6)-(7): swept in the vessel's moving frame, so a cup at 1 or 10 m/s neither
// lets the stream through its wall nor misses what crosses its mouth; particles that hit the
// outside run off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geometry/geometry.hpp"
#include "liquid/liquid.hpp"
#include "world_helpers.hpp"

namespace pourlab::liquid {
namespace {

using testing::at;

struct Sweep {
  double caught_cc = 0;
  int inside_wall = 0;   // particle-steps found inside the cup's body (should be 0)
  int in_wake = 0;       // particle-steps found where the body just passed (tunnelled)
};

/// A cylinder cup sweeps along x under a thin stream at `speed` cm/s.
Sweep sweep(double speed, bool swept) {
  WorldDef d = testing::audited();
  d.swept_catch = swept;
  d.has_floor = true;
  d.floor_height = -20;
  World w(d);
  // The cup is 5.6 cm across. At 10 m/s it stands at x = -4.2 and +4.1 on the steps either
  // side of the stream.
  const double x0 = -55.85;
  const VesselId id = testing::add_vessel(w, "cylinder:r=2.5,h=12,wall=0.3", at(x0, 0, 0), "cup");
  testing::add_tap(w, Vec3(0, 40, 0), 120, 0.5);
  // Let the stream reach the floor before the cup arrives.
  for (int i = 0; i < 60; ++i) w.step();
  Sweep s;
  const geometry::Shape& shape = w.shape(id);
  const int steps = static_cast<int>(std::ceil(120.0 / speed / d.dt));
  for (int i = 1; i <= steps; ++i) {
    const double x = x0 + speed * d.dt * i;
    w.set_pose(id, at(x, 0, 0));
    w.step();
    const ParticleView p = w.particles();
    const geometry::Mat3 rt = geometry::rotation(w.vessel(id).pose.orientation).transpose();
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Vec3 q = rt * (Vec3(p.x[k], p.y[k], p.z[k]) - Vec3(x, 0, 0));
      if (shape.inside_outer(q)) ++s.inside_wall;
      // The wake: what the body swept through this step, behind its trailing wall, below
      // where falling liquid could have entered it from above during the step. Particles
      // there went through the cup.
      if (q.x() < -3.1 && q.x() > -2.8 - speed * d.dt && std::abs(q.z()) < 2 && q.y() > -5 && q.y() < 3)
        ++s.in_wake;
    }
  }
  s.caught_cc = w.vessel(id).volume_cc;
  testing::expect_exact_ledger(w);
  return s;
}

TEST(Catch, CupAtOneMetrePerSecondCatchesTheStream) {
  const Sweep s = sweep(100, true);
  EXPECT_EQ(s.inside_wall, 0);
  EXPECT_EQ(s.in_wake, 0);
  // The mouth (r = 2.5) covers the thin stream for about 4.5 cm of travel at 100 cm/s,
  // ~0.045 s of 120 cc/s = 5.4 cc; the stream's own fall adds a little.
  EXPECT_GT(s.caught_cc, 3.0);
  EXPECT_LT(s.caught_cc, 10.0);
}

TEST(Catch, CupAtTenMetresPerSecondNeverTunnels) {
  const Sweep s = sweep(1000, true);
  EXPECT_EQ(s.inside_wall, 0);
  EXPECT_EQ(s.in_wake, 0);
  EXPECT_GT(s.caught_cc, 0.0);
}

TEST(Catch, PointTestLetsTheFastStreamThrough) {
  // The paper's point test, kept for comparison: at 10 m/s the cup moves 8.3 cm a step,
  // more than its width, so it jumps over the stream and leaves it standing in its wake.
  const Sweep s = sweep(1000, false);
  EXPECT_GT(s.in_wake, 0);
}

TEST(Catch, ParticlesOnTheOutsideRunOffAndAreNotCaught) {
  WorldDef d = testing::audited();
  d.has_floor = true;
  d.floor_height = -10;
  World w(d);
  // Upside down: the stream lands on its bottom.
  const VesselDef cup = testing::vessel_def("cylinder:r=4,h=12,wall=0.3", at(0, 0, 0, 0, M_PI), "upturned");
  const VesselId id = w.add_vessel(cup);
  testing::add_tap(w, Vec3(0.5, 30, 0), 60, 1);
  const geometry::Shape& shape = w.shape(id);
  const geometry::Mat3 rt = geometry::rotation(cup.pose.orientation).transpose();
  for (int i = 0; i < 480; ++i) {
    w.step();
    const ParticleView p = w.particles();
    for (std::size_t k = 0; k < p.size(); ++k)
      ASSERT_FALSE(shape.inside_outer(rt * Vec3(p.x[k], p.y[k], p.z[k]))) << "step " << i;
  }
  EXPECT_EQ(w.vessel(id).volume_cc, 0.0);
  EXPECT_GT(w.last_step_stats().ran_off, 0u);
  const Ledger l = w.ledger();
  EXPECT_GT(l.total.spilled, 0);  // it ran off the sides onto the floor
  testing::expect_exact_ledger(w);
}

// The detailed test drops a path that stays beyond the wall's reach about the cup's axis
// (its outer vertices' distance plus the tessellation pad) before the triangle loop. A path
// that only just reaches inside it -- tangent to the wall 1e-4 cm inside a vertex of the
// side, where it cuts the two faces meeting there -- must still hit the wall and run off; one
// tangent just beyond the reach flies on untouched.
TEST(Catch, PathGrazingTheRoundWallAtTheAxisReachRunsOff) {
  for (const char* spec : {"cylinder:r=3,h=6", "cylinder:r=2.5,h=12,wall=0.3"}) {
    const auto shape = geometry::parse_shape(spec);
    // The outermost vertex (on the side, where a vertical edge joins two faces) and the
    // horizontal tangent to the side through its edge, at half the body's height.
    const geometry::Mesh& mesh = shape->outer_mesh().triangles.empty() ? shape->cavity_mesh() : shape->outer_mesh();
    Vec3 vertex = mesh.vertices.front();
    double ylo = 1e300, yhi = -1e300;
    for (const Vec3& v : mesh.vertices) {
      if (v.x() * v.x() + v.z() * v.z() > vertex.x() * vertex.x() + vertex.z() * vertex.z()) vertex = v;
      ylo = std::min(ylo, v.y());
      yhi = std::max(yhi, v.y());
    }
    const double r = std::hypot(vertex.x(), vertex.z()), mid = 0.5 * (ylo + yhi);
    const Vec3 out(vertex.x() / r, 0, vertex.z() / r), along(-out.z(), 0, out.x());
    for (const double offset : {-1e-4, 0.01 + 1e-3 * shape->radius() + 0.01}) {
      WorldDef d = testing::audited();
      World w(d);
      const VesselId id = testing::add_vessel(w, shape, at(0, 0, 0));
      // One step from 0.3 cm before the tangent point to 0.3 cm past it (gravity moves it
      // 0.07 cm down meanwhile), starting well clear of the faces.
      const Vec3 start = (r + offset) * out + Vec3(0, mid, 0) - 0.3 * along;
      w.emit_particle(start, along * (0.6 / d.dt));
      w.step();
      const ParticleView p = w.particles();
      ASSERT_EQ(p.size(), 1u) << spec;
      const Vec3 q(p.x[0], p.y[0], p.z[0]);
      EXPECT_FALSE(shape->inside_outer(q)) << spec << " offset " << offset;
      EXPECT_EQ(w.vessel(id).volume_cc, 0.0) << spec;
      if (offset < 0) {
        EXPECT_EQ(w.last_step_stats().ran_off, 1u) << spec;
        // Stopped at the first face it met, short of the tangent point.
        EXPECT_LT(q.dot(along), 0.0) << spec;
      } else {
        EXPECT_EQ(w.last_step_stats().ran_off, 0u) << spec;
        EXPECT_NEAR(q.dot(along), 0.3, 1e-4) << spec;
      }
      testing::expect_exact_ledger(w);
    }
  }
}

// The broad phase keeps its grid while the vessels' bounds stay the same: a cup that stood
// still, moved under another stream and stands still again must catch there, not where it
// stood.
TEST(Catch, CupMovedAfterStandingStillCatchesWhereItNowStands) {
  WorldDef d = testing::audited();
  d.has_floor = true;
  d.floor_height = 0;
  World w(d);
  const VesselId id = testing::add_vessel(w, "cylinder:r=3,h=6", at(0, 3, 0));
  testing::add_tap(w, Vec3(20, 30, 0), 30, 0.5);
  for (int i = 0; i < 60; ++i) w.step();  // the stream lands on the floor beside the cup
  EXPECT_EQ(w.vessel(id).volume_cc, 0.0);
  EXPECT_GT(w.ledger().total.spilled, 0);
  w.set_pose(id, at(20, 3, 0));
  // What was below the rim when the cup arrived lands within a few steps ...
  for (int i = 0; i < 10; ++i) w.step();
  const Quanta spilled = w.ledger().total.spilled;
  const double held = w.vessel(id).volume_cc;
  for (int i = 0; i < 60; ++i) w.step();
  // ... and from then on the cup catches the whole stream: 0.5 s at 30 cc/s.
  EXPECT_NEAR(w.vessel(id).volume_cc - held, 15.0, 0.2);
  EXPECT_EQ(w.ledger().total.spilled, spilled);
  testing::expect_exact_ledger(w);
}

TEST(Catch, TapInsideAVesselIsAllCaught) {
  World w(testing::audited());
  const VesselId id = testing::add_vessel(w, "box:w=20,h=20,d=20", at(0, 10, 0));
  testing::add_tap(w, Vec3(0, 8, 0), 30);  // inside the box
  for (int i = 0; i < 240; ++i) w.step();
  const Ledger l = w.ledger();
  // All but the particles born in the last step (caught in the next) are in the box.
  EXPECT_LE(l.total.in_flight, 3 * w.quanta_per_particle());
  EXPECT_EQ(l.total.in_vessels + l.total.in_flight, l.total.emitted);
  EXPECT_NEAR(w.vessel(id).volume_cc + to_cc(l.total.in_flight), 60.0, 1e-9);
}

TEST(Catch, VesselAtTheKillHeightStillCatches) {
  WorldDef d = testing::audited();
  d.kill_height = 0;
  World w(d);
  // Its bottom 5 cm below the kill height, mouth 5 cm above.
  testing::add_vessel(w, "box:w=20,h=10,d=20", at(0, 0, 0));
  testing::add_tap(w, Vec3(0, 30, 0), 30);
  for (int i = 0; i < 240; ++i) w.step();
  const Ledger l = w.ledger();
  EXPECT_EQ(l.total.drained, 0);
  EXPECT_GT(l.total.in_vessels, 0);
  testing::expect_exact_ledger(w);
}

TEST(Catch, ManyVesselsUseTheGridAndCatchTheirShare) {
  // 100 cups in a grid under a wide tap: each catches something, and the total caught plus
  // what fell between them is all there is.
  WorldDef d = testing::audited();
  d.has_floor = true;
  World w(d);
  for (int i = 0; i < 10; ++i)
    for (int k = 0; k < 10; ++k)
      testing::add_vessel(w, "cylinder:r=3,h=6", at(-45 + 10 * i, 3, -45 + 10 * k), "cup" + std::to_string(i * 10 + k));
  testing::add_tap(w, Vec3(0, 40, 0), 5000, 70);  // radius 70: covers the corner cups too
  for (int i = 0; i < 120; ++i) w.step();
  int with_liquid = 0;
  for (std::size_t v = 0; v < w.vessel_count(); ++v)
    if (w.vessel(w.vessel_id(v)).volume_cc > 0) ++with_liquid;
  EXPECT_EQ(with_liquid, 100);
  testing::expect_exact_ledger(w);
}

}  // namespace
}  // namespace pourlab::liquid
