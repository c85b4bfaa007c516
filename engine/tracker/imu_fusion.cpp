// Madgwick's IMU filter with a still-time gyroscope bias (imu_fusion.hpp).
#include "tracker/imu_fusion.hpp"

#include <cmath>

namespace pourlab::tracker {

namespace {

constexpr double kGravity = 9.80665;

/// The attitude that turns the measured "up" (a, normalised) onto the world's +y, with no
/// turn about y: the pad's tilt alone.
Eigen::Quaterniond tilt_from_gravity(const Eigen::Vector3d& a) {
  return Eigen::Quaterniond::FromTwoVectors(a.normalized(), Eigen::Vector3d::UnitY());
}

}  // namespace

ImuFusion::ImuFusion(ImuFusionParams params) : params_(params) {}

void ImuFusion::update(double dt, const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel) {
  if (!(dt > 0 && dt <= 0.5) || !gyro.allFinite() || !accel.allFinite()) return;
  const double a_norm = accel.norm();
  if (!started_) {
    if (a_norm < 1e-6) return;  // no gravity yet to set the tilt from
    q_ = tilt_from_gravity(accel);
    started_ = true;
    return;
  }
  // Stillness, and the bias learnt while it lasts.
  const bool quiet = (gyro - bias_).cwiseAbs().maxCoeff() < params_.still_rate &&
                     std::abs(a_norm - kGravity) < params_.still_accel;
  still_for_ = quiet ? still_for_ + dt : 0;
  if (still()) bias_ += (1.0 - std::exp(-dt / params_.bias_time)) * (gyro - bias_);
  const Eigen::Vector3d w = gyro - bias_;

  // q' = 1/2 q (0, w) - beta * grad / |grad|, grad from f(q) = R(q)^T e_y - a / |a|.
  const double qw = q_.w(), qx = q_.x(), qy = q_.y(), qz = q_.z();
  Eigen::Vector4d dq(0.5 * (-qx * w.x() - qy * w.y() - qz * w.z()), 0.5 * (qw * w.x() + qy * w.z() - qz * w.y()),
                     0.5 * (qw * w.y() - qx * w.z() + qz * w.x()), 0.5 * (qw * w.z() + qx * w.y() - qy * w.x()));
  if (a_norm > 1e-6) {
    const Eigen::Vector3d a = accel / a_norm;
    // R^T e_y: the world's up seen in the pad's frame (the middle row of R).
    const Eigen::Vector3d f(2 * (qx * qy + qw * qz) - a.x(), 1 - 2 * (qx * qx + qz * qz) - a.y(),
                            2 * (qy * qz - qw * qx) - a.z());
    Eigen::Matrix<double, 3, 4> J;  // d f / d (w, x, y, z)
    J << 2 * qz, 2 * qy, 2 * qx, 2 * qw,
         0, -4 * qx, 0, -4 * qz,
         -2 * qx, -2 * qw, 2 * qz, 2 * qy;
    const Eigen::Vector4d grad = J.transpose() * f;
    const double n = grad.norm();
    if (n > 1e-12) dq -= params_.beta * grad / n;
  }
  Eigen::Vector4d q(qw, qx, qy, qz);
  q += dq * dt;
  q.normalize();
  q_ = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

void ImuFusion::recentre() {
  // The heading: where the pad's forward (-z) points, seen from above.
  const Eigen::Vector3d forward = q_ * Eigen::Vector3d(0, 0, -1);
  if (std::hypot(forward.x(), forward.z()) < 1e-6) return;  // pointing straight up or down
  const double heading = std::atan2(-forward.x(), -forward.z());  // about +y, 0 = forward
  q_ = (Eigen::Quaterniond(Eigen::AngleAxisd(-heading, Eigen::Vector3d::UnitY())) * q_).normalized();
}

}  // namespace pourlab::tracker
