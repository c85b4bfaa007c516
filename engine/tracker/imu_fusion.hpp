#pragma once
// A gamepad held like a cup: its attitude from the gyroscope and the accelerometer.
//
// The fusion is Madgwick's gradient-descent filter for an IMU (S. O. H. Madgwick, A. J. L.
// Harrison and R. Vaidyanathan, "Estimation of IMU and MARG orientation using a gradient
// descent algorithm", IEEE ICORR 2011): the gyroscope's rate is integrated, and a step of
// size beta along the gradient that turns the measured gravity onto the predicted one
// corrects its drift in tilt. Gravity says nothing of the heading, so a gyroscope's bias
// would turn a still pad about the vertical for ever: the bias is learnt while the pad is
// still (the rates small and steady, the acceleration that of gravity alone) and taken off.
//
// Frame: SDL's for a game controller held in front of the trainee -- x right, y up, z towards
// the trainee (the scene's and opentrack's too); gyroscope in rad/s about those axes,
// accelerometer in m/s^2 reading +g on y at rest. attitude() maps the pad's frame to the
// world's (y up).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pourlab::tracker {

struct ImuFusionParams {
  /// The gradient step, rad/s: Madgwick's beta = sqrt(3/4) x the gyroscope's error. 0.05
  /// follows a pour's tilt with the accelerometer's help and corrects a drift of 3 deg/s.
  double beta = 0.05;
  /// Still: every rate under this (rad/s) and |a| within still_accel of g (m/s^2) ...
  double still_rate = 0.08;
  double still_accel = 0.6;
  /// ... for this long (s); then the bias is learnt with this time constant (s).
  double still_time = 0.3;
  double bias_time = 1.0;
};

class ImuFusion {
 public:
  explicit ImuFusion(ImuFusionParams params = {});
  /// One sensor reading dt seconds after the last (0 < dt <= 0.5; others are skipped, as is
  /// a reading with a NaN). The first sets the tilt from gravity alone.
  void update(double dt, const Eigen::Vector3d& gyro_rad_s, const Eigen::Vector3d& accel_m_s2);
  Eigen::Quaterniond attitude() const { return q_; }
  /// Takes the heading out (the pad's forward now points to the world's -z); tilt kept.
  void recentre();
  Eigen::Vector3d gyro_bias() const { return bias_; }
  bool still() const { return still_for_ >= params_.still_time; }
  bool started() const { return started_; }

 private:
  ImuFusionParams params_;
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  double still_for_ = 0;
  bool started_ = false;
};

}  // namespace pourlab::tracker
