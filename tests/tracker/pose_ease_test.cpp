// The ease back to the hand after a lost tracker (task/pose_ease.hpp): bounded, monotone,
// no overshoot, exactly the live pose at the end of kReconnectEaseSeconds.
#include "task/pose_ease.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.hpp"

using namespace pourlab;
using pourlab::task::ease_pose;
using pourlab::task::kReconnectEaseSeconds;
using pourlab::task::PoseEase;
using pourlab::task::smoothstep;

namespace {

geometry::Pose pose(double x, double y, double z, double theta, double phi, double psi) {
  geometry::Pose p;
  p.position = {x, y, z};
  p.orientation = {theta, phi, psi};
  return p;
}

}  // namespace

TEST(PoseEase, SmoothstepIsClampedMonotoneAndFlatAtItsEnds) {
  EXPECT_EQ(smoothstep(-1), 0);
  EXPECT_EQ(smoothstep(0), 0);
  EXPECT_EQ(smoothstep(1), 1);
  EXPECT_EQ(smoothstep(2), 1);
  EXPECT_DOUBLE_EQ(smoothstep(0.5), 0.5);
  double last = 0;
  for (int i = 1; i <= 1000; ++i) {
    const double s = smoothstep(i / 1000.0);
    EXPECT_GE(s, last);
    last = s;
  }
  // No speed at either end: the vessel neither starts nor stops with a jolt.
  EXPECT_LT(smoothstep(0.001), 1e-5);
  EXPECT_GT(smoothstep(0.999), 1 - 1e-5);
}

TEST(PoseEase, StaysBetweenWhereItStoodAndTheHandAndEndsOnTheHand) {
  const geometry::Pose from = pose(0, 10, 0, 0.1, 0, 0);
  const geometry::Pose to = pose(8, 4, -6, -0.5, 0.3, 1.0);
  PoseEase ease;
  const double t0 = 12.5, dt = 1.0 / 120;
  ease.start(from, t0);
  double last_x = from.position.x();
  for (double t = t0; t < t0 + kReconnectEaseSeconds - 1e-9; t += dt) {
    const geometry::Pose p = ease.apply(to, t);
    ASSERT_TRUE(ease.active());
    // Every coordinate within [from, to]: bounded, no overshoot.
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(p.position[k], std::min(from.position[k], to.position[k]) - 1e-12);
      EXPECT_LE(p.position[k], std::max(from.position[k], to.position[k]) + 1e-12);
    }
    EXPECT_GE(p.orientation.theta, to.orientation.theta - 1e-12);
    EXPECT_LE(p.orientation.theta, from.orientation.theta + 1e-12);
    EXPECT_GE(p.position.x(), last_x);  // monotone towards the hand
    last_x = p.position.x();
  }
  EXPECT_EQ(ease.apply(to, t0).position, from.position);  // the first step does not move it
  const geometry::Pose end = ease.apply(to, t0 + kReconnectEaseSeconds);
  EXPECT_EQ(end.position, to.position);
  EXPECT_EQ(end.orientation, to.orientation);
  EXPECT_FALSE(ease.active());
  // Over: the live pose as it comes.
  const geometry::Pose later = pose(1, 2, 3, 0, 0, 0);
  EXPECT_EQ(ease.apply(later, t0 + 5).position, later.position);
}

TEST(PoseEase, HalfwayIsHalfwayAndAnglesTakeTheShorterWay) {
  const geometry::Pose from = pose(0, 0, 0, 0, 0, kPi - 0.1);
  const geometry::Pose to = pose(2, 0, 0, 0, 0, -kPi + 0.1);  // 0.2 rad away across the wrap
  const geometry::Pose half = ease_pose(from, to, 0.5);
  EXPECT_DOUBLE_EQ(half.position.x(), 1.0);
  EXPECT_NEAR(half.orientation.psi, kPi, 1e-12);  // not through 0, a full turn round
}

TEST(PoseEase, NothingStartedGivesTheLivePose) {
  PoseEase ease;
  const geometry::Pose to = pose(3, 2, 1, 0.2, 0.1, 0);
  EXPECT_EQ(ease.apply(to, 0).position, to.position);
  ease.start(pose(0, 0, 0, 0, 0, 0), 1.0);
  ease.cancel();
  EXPECT_EQ(ease.apply(to, 1.0).position, to.position);
}
