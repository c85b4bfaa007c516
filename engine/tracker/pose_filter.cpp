// The One Euro filter on a pose, and the prediction (pose_filter.hpp).
#include "tracker/pose_filter.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace pourlab::tracker {

namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr double kDegPerRad = 57.29577951308232;

/// The smoothing factor of a first-order low-pass with cutoff fc for a step of dt.
double alpha(double cutoff_hz, double dt) { return 1.0 / (1.0 + 1.0 / (kTwoPi * cutoff_hz * dt)); }

/// The rotation vector (axis times angle, radians) of q, the shorter way round.
Eigen::Vector3d rotation_vector(Eigen::Quaterniond q) {
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::AngleAxisd aa(q);
  return aa.axis() * aa.angle();
}

Eigen::Quaterniond exp_rotation(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle < 1e-15) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

}  // namespace

void validate(const PoseFilterParams& p) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0; };
  if (!positive(p.min_cutoff_hz) || !positive(p.min_cutoff_rot_hz) || !positive(p.d_cutoff_hz))
    throw InputError("pose filter: the cutoffs must be positive finite numbers (Hz)");
  if (!non_negative(p.beta) || !non_negative(p.beta_rot))
    throw InputError("pose filter: beta must be a non-negative finite number");
  if (!positive(p.speed_baseline) || p.speed_baseline > 1)
    throw InputError("pose filter: the speed baseline must be in (0, 1] s");
  if (!non_negative(p.max_lag_compensation) || p.max_lag_compensation > 1)
    throw InputError("pose filter: the lag compensation cap must be in [0, 1] s");
}

PoseFilter::PoseFilter(PoseFilterParams params) : params_(params) { validate(params_); }

const PoseFilter::Past& PoseFilter::baseline_record(double t) const {
  // Walk back from the one before the newest while within the baseline.
  const std::size_t remembered = std::min(count_, kHistory);
  std::size_t chosen = (count_ - 1) % kHistory;  // the newest: used when it is all there is
  for (std::size_t back = 1; back <= remembered; ++back) {
    const std::size_t i = (count_ - back) % kHistory;
    if (back > 1 && t - history_[i].t > params_.speed_baseline) break;
    chosen = i;
  }
  return history_[chosen];
}

void PoseFilter::add(double t_arrival, const Eigen::Vector3d& position, const Eigen::Quaterniond& attitude) {
  if (!std::isfinite(t_arrival) || !position.allFinite() || !attitude.coeffs().allFinite()) return;
  double t = t_arrival;
  const Eigen::Quaterniond q = attitude.normalized();
  if (count_ == 0) {
    position_ = position;
    attitude_ = q;
    velocity_.setZero();
    angular_velocity_.setZero();
    cutoff_ = params_.min_cutoff_hz;
    cutoff_rot_ = params_.min_cutoff_rot_hz;
  } else {
    // Records that arrived in one read share an arrival time: the later is the newer, so it
    // is taken 1 ms after the last (steady clocks never go back, so nothing else is earlier).
    if (t <= last_t_) t = last_t_ + 1e-3;
    const double dt = t - last_t_;
    const Past& base = baseline_record(t);
    const double span = t - base.t;
    const Eigen::Vector3d raw_velocity = (position - base.position) / span;
    const Eigen::Vector3d raw_omega = rotation_vector(q * base.attitude.conjugate()) / span;
    const double ad = alpha(params_.d_cutoff_hz, dt);
    velocity_ += ad * (raw_velocity - velocity_);
    angular_velocity_ += ad * (raw_omega - angular_velocity_);
    cutoff_ = params_.min_cutoff_hz + params_.beta * velocity_.norm();
    cutoff_rot_ = params_.min_cutoff_rot_hz + params_.beta_rot * angular_velocity_.norm() * kDegPerRad;
    position_ += alpha(cutoff_, dt) * (position - position_);
    attitude_ = attitude_.slerp(alpha(cutoff_rot_, dt), q).normalized();
  }
  history_[count_ % kHistory] = {t, position, q};
  ++count_;
  last_t_ = t;
}

double PoseFilter::horizon(double latency, double cutoff_hz) const {
  if (!params_.predict || !(latency >= 0) || !std::isfinite(latency)) return 0;
  // At constant speed a first-order low-pass trails by 1 / (2 pi fc) seconds.
  return std::min(latency, 1.0) + std::min(1.0 / (kTwoPi * cutoff_hz), params_.max_lag_compensation);
}

Eigen::Vector3d PoseFilter::predicted_position(double latency) const {
  return position_ + velocity_ * horizon(latency, cutoff_);
}

Eigen::Quaterniond PoseFilter::predicted_attitude(double latency) const {
  return (exp_rotation(angular_velocity_ * horizon(latency, cutoff_rot_)) * attitude_).normalized();
}

}  // namespace pourlab::tracker
