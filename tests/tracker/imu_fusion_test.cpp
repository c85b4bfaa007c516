// The gamepad's attitude from its gyroscope and accelerometer (tracker/imu_fusion.hpp) on
// synthetic sensor streams with a gyroscope bias and noise: a still pad drifts under 1 degree
// a minute, a 90 degree turn at 180 deg/s (a pour's tilt, and a turn about the vertical,
// which gravity cannot see) is tracked within 2 degrees, and odd readings change nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tracker/imu_fusion.hpp"

using namespace pourlab::tracker;

namespace {

constexpr double kG = 9.80665, kDeg = M_PI / 180;

/// A pad whose true attitude the test sets; readings as a real pad's: the rates about its
/// own axes plus a bias and noise, the accelerometer's gravity in its own frame plus noise.
class SyntheticPad {
 public:
  explicit SyntheticPad(Eigen::Quaterniond start, Eigen::Vector3d bias = Eigen::Vector3d(0.02, -0.015, 0.01))
      : q_(start), bias_(bias), rng_(5) {}
  /// Turns the pad at `w` (rad/s, world axes) for dt and feeds the fusion one reading.
  void step(ImuFusion& f, double dt, const Eigen::Vector3d& w_world = Eigen::Vector3d::Zero()) {
    const double angle = w_world.norm() * dt;
    if (angle > 0) q_ = (Eigen::Quaterniond(Eigen::AngleAxisd(angle, w_world.normalized())) * q_).normalized();
    const Eigen::Vector3d w_pad = q_.conjugate() * w_world;
    const Eigen::Vector3d gyro = w_pad + bias_ + Eigen::Vector3d(n(0.003), n(0.003), n(0.003));
    const Eigen::Vector3d accel = q_.conjugate() * Eigen::Vector3d(0, kG, 0) + Eigen::Vector3d(n(0.05), n(0.05), n(0.05));
    f.update(dt, gyro, accel);
  }
  const Eigen::Quaterniond& truth() const { return q_; }

 private:
  double n(double sigma) { return std::normal_distribution<double>(0, sigma)(rng_); }
  Eigen::Quaterniond q_;
  Eigen::Vector3d bias_;
  std::mt19937_64 rng_;
};

double degrees_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) { return a.angularDistance(b) / kDeg; }

}  // namespace

TEST(ImuFusion, AStillPadDriftsUnderOneDegreeAMinute) {
  const Eigen::Quaterniond tilted(Eigen::AngleAxisd(20 * kDeg, Eigen::Vector3d::UnitX()));
  SyntheticPad pad(tilted);
  ImuFusion f;
  const double dt = 1.0 / 200;  // DualShock 4 and DualSense report at 250 Hz, Switch Pro at 200
  for (int k = 0; k < 5 * 200; ++k) pad.step(f, dt);  // 5 s: the bias is learnt while still
  EXPECT_TRUE(f.still());
  const Eigen::Quaterniond at_5s = f.attitude();
  for (int k = 0; k < 60 * 200; ++k) pad.step(f, dt);
  const double drift = degrees_between(f.attitude(), at_5s);
  EXPECT_LT(drift, 1.0);
  EXPECT_LT(degrees_between(f.attitude(), pad.truth()) , 2.0);  // and the tilt is the true one
  EXPECT_NEAR(f.gyro_bias().x(), 0.02, 0.003);
  RecordProperty("drift_deg_per_minute", std::to_string(drift));
  // Without the bias learnt the heading would turn 0.57 deg/s about the vertical: 34 degrees.
}

TEST(ImuFusion, TracksA90DegreeTiltAt180DegreesPerSecond) {
  for (const Eigen::Vector3d axis : {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()}) {
    SyntheticPad pad(Eigen::Quaterniond::Identity());
    ImuFusion f;
    const double dt = 1.0 / 200;
    for (int k = 0; k < 3 * 200; ++k) pad.step(f, dt);  // still: the bias learnt
    double worst = 0;
    for (int k = 0; k < 100; ++k) {  // 0.5 s at pi rad/s: 90 degrees
      pad.step(f, dt, M_PI * axis);
      worst = std::max(worst, degrees_between(f.attitude(), pad.truth()));
    }
    for (int k = 0; k < 200; ++k) {  // held there a second
      pad.step(f, dt);
      worst = std::max(worst, degrees_between(f.attitude(), pad.truth()));
    }
    EXPECT_LT(worst, 2.0) << "about " << axis.transpose();
    EXPECT_NEAR(degrees_between(pad.truth(), Eigen::Quaterniond::Identity()), 90.0, 1e-6);
  }
}

TEST(ImuFusion, FirstReadingSetsTheTiltAndRecentreKeepsIt) {
  ImuFusion f;
  EXPECT_FALSE(f.started());
  const Eigen::Quaterniond truth = Eigen::Quaterniond(Eigen::AngleAxisd(40 * kDeg, Eigen::Vector3d::UnitY())) *
                                   Eigen::Quaterniond(Eigen::AngleAxisd(30 * kDeg, Eigen::Vector3d::UnitZ()));
  f.update(0.005, Eigen::Vector3d::Zero(), truth.conjugate() * Eigen::Vector3d(0, kG, 0));
  ASSERT_TRUE(f.started());
  // Gravity gives the tilt, not the heading: compare the world's up seen from the pad.
  EXPECT_TRUE((f.attitude().conjugate() * Eigen::Vector3d::UnitY()).isApprox(truth.conjugate() * Eigen::Vector3d::UnitY(), 1e-9));
  // A heading of 50 degrees is taken out; the tilt (the up axis's angle from vertical) stays.
  SyntheticPad pad(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero());
  ImuFusion g;
  for (int k = 0; k < 200; ++k) pad.step(g, 0.005);
  for (int k = 0; k < 50; ++k) pad.step(g, 0.005, Eigen::Vector3d(0, kDeg / 0.005, 0));  // 50 degrees about y
  for (int k = 0; k < 50; ++k) pad.step(g, 0.005, Eigen::Vector3d(0, 0, 0.4 * kDeg / 0.005));  // 20 degrees of roll
  const double tilt_before = std::acos((g.attitude() * Eigen::Vector3d::UnitY()).y());
  g.recentre();
  const Eigen::Vector3d forward = g.attitude() * Eigen::Vector3d(0, 0, -1);
  EXPECT_NEAR(std::atan2(-forward.x(), -forward.z()), 0.0, 1e-9);
  EXPECT_NEAR(std::acos((g.attitude() * Eigen::Vector3d::UnitY()).y()), tilt_before, 1e-9);
  EXPECT_NEAR(tilt_before, 20 * kDeg, 2 * kDeg);
}

TEST(ImuFusion, OddReadingsChangeNothingAndASpinStaysBounded) {
  ImuFusion f;
  f.update(0.005, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, kG, 0));
  const Eigen::Quaterniond q = f.attitude();
  f.update(0.005, Eigen::Vector3d(std::nan(""), 0, 0), Eigen::Vector3d(0, kG, 0));
  f.update(0.005, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, std::nan(""), 0));
  f.update(0, Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(0, kG, 0));
  f.update(-1, Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(0, kG, 0));
  f.update(10, Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(0, kG, 0));
  EXPECT_TRUE(f.attitude().isApprox(q));
  f.update(0.005, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());  // free fall: the gyroscope alone
  EXPECT_TRUE(f.attitude().coeffs().allFinite());
  for (int k = 0; k < 2000; ++k) {
    f.update(0.005, Eigen::Vector3d(20, -20, 20), Eigen::Vector3d(30, -40, 50));
    ASSERT_NEAR(f.attitude().norm(), 1.0, 1e-9);
  }
}
