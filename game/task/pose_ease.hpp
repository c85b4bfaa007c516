#pragma once
// The held vessel's way back to the hand after a lost tracker: on reconnect the tracker's
// pose may be far from where the vessel stood while the stream was gone (the trainee kept
// moving), and a jump there would fling the liquid. Instead the vessel eases from where it
// stood to the live pose over kReconnectEaseSeconds of simulation time, by smoothstep
// (3u^2 - 2u^3: no speed at either end, never past the target). The eased pose is what the
// input gives, so it is what the world takes and a recording keeps: replays reproduce it.
#include "geometry/geometry.hpp"

namespace pourlab::task {

/// How long the vessel takes to reach the hand after the tracker reconnects (s).
inline constexpr double kReconnectEaseSeconds = 0.3;

/// smoothstep: 0 below 0, 1 above 1, 3u^2 - 2u^3 between (monotone, so no overshoot).
double smoothstep(double u);

/// The pose a fraction `u` (0..1, clamped) of the way from `from` to `to`: positions along
/// the segment, each angle along its shorter way round (so an angle near +-pi does not swing
/// through a full turn).
geometry::Pose ease_pose(const geometry::Pose& from, const geometry::Pose& to, double u);

/// One ease at a time: start() where the vessel stands, then apply() to each live pose.
class PoseEase {
 public:
  explicit PoseEase(double seconds = kReconnectEaseSeconds) : seconds_(seconds) {}
  /// Eases from `from`, starting at simulation time `t`.
  void start(const geometry::Pose& from, double t) {
    from_ = from;
    t0_ = t;
    active_ = true;
  }
  void cancel() { active_ = false; }
  bool active() const { return active_; }
  /// The pose to give at time `t` for the live pose `to`; `to` itself once the ease is over
  /// (or when none is running).
  geometry::Pose apply(const geometry::Pose& to, double t);

 private:
  double seconds_;
  geometry::Pose from_;
  double t0_ = 0;
  bool active_ = false;
};

}  // namespace pourlab::task
