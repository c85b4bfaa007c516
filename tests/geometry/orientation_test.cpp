#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/geometry.hpp"

using namespace pourlab::geometry;

TEST(Orientation, IdentityWhenAllZero) {
  EXPECT_TRUE(rotation({}).isApprox(Mat3::Identity(), 1e-15));
}

TEST(Orientation, PhiTiltsUpAxisTowardsZ) {
  // Rx(phi) takes y = (0,1,0) to (0, cos phi, sin phi).
  const Vec3 up = rotation({0, std::numbers::pi / 6, 0}) * Vec3::UnitY();
  EXPECT_NEAR(up.y(), std::cos(std::numbers::pi / 6), 1e-15);
  EXPECT_NEAR(up.z(), std::sin(std::numbers::pi / 6), 1e-15);
}

TEST(Orientation, ThetaIsAppliedAfterPhi) {
  const Orientation o{0.3, 0.5, 0.0};
  const Mat3 expected = rotation({0.3, 0, 0}) * rotation({0, 0.5, 0});
  EXPECT_TRUE(rotation(o).isApprox(expected, 1e-15));
}

TEST(Orientation, PsiDoesNotChangeTilt) {
  EXPECT_NEAR(tilt_angle({0.2, 0.4, 0.0}), tilt_angle({0.2, 0.4, 1.3}), 1e-15);
  const Vec3 a = rotation({0.2, 0.4, 0.0}) * Vec3::UnitY();
  const Vec3 b = rotation({0.2, 0.4, 1.3}) * Vec3::UnitY();
  EXPECT_TRUE(a.isApprox(b, 1e-14));
}

TEST(Orientation, TiltAngleUpsideDown) {
  EXPECT_NEAR(tilt_angle({std::numbers::pi, 0, 0}), std::numbers::pi, 1e-12);
}
