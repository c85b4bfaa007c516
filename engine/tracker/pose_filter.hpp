#pragma once
// Smoothing and prediction of a tracked pose (docs/tracker.md, "Smoothing and prediction").
//
// Every tracker is noisy and late: a raw pose jitters at rest and lags a quick move. The
// smoothing is the One Euro filter (Casiez, Roussel and Vogel, "1 Euro filter: a simple
// speed-based low-pass filter for noisy input in interactive systems", CHI 2012): a first-
// order low-pass whose cutoff rises with the speed, min_cutoff + beta |v|, so a still cup is
// smoothed hard and a moving one hardly at all. One change from the paper: the speed that
// sets the cutoff is taken over a baseline of `speed_baseline` seconds (the oldest record
// within it) rather than between consecutive records, then low-passed at d_cutoff; between
// records 1/60 s apart the tracker's noise alone reads as several cm/s, which held the
// cutoff up at rest (4x less jitter at best, where the baseline gives 7x at the same lag).
// The attitude is filtered the same way on the rotation group (slerp towards the record by
// the same alpha, the speed the angle turned over the baseline).
//
// The prediction extrapolates the smoothed pose at constant velocity over the input's
// latency -- the record's time on the wire plus its age when it is used -- and over the
// smoothing's own lag at the current cutoff (1 / (2 pi fc) for a first-order low-pass at
// constant speed), the latter capped at `max_lag_compensation` so a still cup's tiny
// velocity noise is not projected far.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstddef>

namespace pourlab::tracker {

struct PoseFilterParams {
  // Position (cm, cm/s).
  double min_cutoff_hz = 0.1;   // the cutoff of a still cup
  double beta = 0.7;            // cutoff added per cm/s
  // Attitude (degrees, degrees/s): 0.1 cm of position noise reads like 0.2 degrees of turn
  // on a tracker's receiver, so half the position's beta.
  double min_cutoff_rot_hz = 0.1;
  double beta_rot = 0.35;       // cutoff added per degree/s
  double d_cutoff_hz = 1.0;     // the low-pass of the speed estimate
  double speed_baseline = 0.1;  // s: the speed is measured over this span of records
  bool predict = true;
  double max_lag_compensation = 0.03;  // s
};

/// Throws InputError unless every parameter is finite and positive (cutoffs, baseline) or
/// non-negative (betas, the lag cap).
void validate(const PoseFilterParams& p);

class PoseFilter {
 public:
  explicit PoseFilter(PoseFilterParams params = {});
  /// A new record that arrived at time t (seconds; one at or before the last -- records
  /// read together share their arrival -- is taken 1 ms after it). Position in cm, attitude
  /// a unit quaternion; a record with a NaN or an infinity is ignored.
  void add(double t, const Eigen::Vector3d& position, const Eigen::Quaterniond& attitude);
  bool empty() const { return count_ == 0; }
  /// The smoothed pose at the last record.
  Eigen::Vector3d position() const { return position_; }
  Eigen::Quaterniond attitude() const { return attitude_; }
  /// The smoothed pose extrapolated `latency` seconds past the last record (and over the
  /// smoothing's lag, capped), when params.predict; else the smoothed pose.
  Eigen::Vector3d predicted_position(double latency) const;
  Eigen::Quaterniond predicted_attitude(double latency) const;
  /// Velocity (cm/s) and angular velocity (rad/s, world axes) estimates, low-passed.
  Eigen::Vector3d velocity() const { return velocity_; }
  Eigen::Vector3d angular_velocity() const { return angular_velocity_; }
  void reset() { count_ = 0; }
  const PoseFilterParams& params() const { return params_; }

 private:
  struct Past {
    double t;
    Eigen::Vector3d position;
    Eigen::Quaterniond attitude;
  };
  /// The oldest remembered record within the speed baseline of t (never the newest).
  const Past& baseline_record(double t) const;
  double horizon(double latency, double cutoff_hz) const;

  PoseFilterParams params_;
  static constexpr std::size_t kHistory = 64;  // records remembered (> baseline x rate)
  std::array<Past, kHistory> history_{};
  std::size_t count_ = 0;  // records taken (the newest is history_[(count_ - 1) % kHistory])
  double last_t_ = 0;
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond attitude_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_ = Eigen::Vector3d::Zero();
  double cutoff_ = 0, cutoff_rot_ = 0;  // the cutoffs of the last record
};

}  // namespace pourlab::tracker
