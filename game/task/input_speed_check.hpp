#pragma once
// Watches another input for a hand no person has: a pose further from the held vessel's
// current one than `limit` cm/s allows in one step. `pourlab check` wraps the demo in it, so
// a demo that jumps (a keyframe at t = 0 away from where setup put the vessel, a hand-over
// that carries the new vessel to the old hand) fails the check with the time it happened.
#include <memory>
#include <optional>
#include <string>

#include "task/input.hpp"

namespace pourlab::task {

/// The first too-fast step a SpeedCheck saw.
struct SpeedViolation {
  double time = 0;       // s, the step's end
  double speed = 0;      // cm/s
};

class SpeedCheck : public PoseInput {
 public:
  /// `dt` the simulation step (s), `limit` cm/s (a hand: 200).
  SpeedCheck(std::unique_ptr<PoseInput> inner, double dt, double limit)
      : inner_(std::move(inner)), dt_(dt), limit_(limit) {}
  std::string name() const override { return inner_->name(); }
  InputSample sample(double t, const geometry::Pose& current) override {
    InputSample s = inner_->sample(t, current);
    const double speed = (s.pose.position - current.position).norm() / dt_;
    if (s.valid && !first_ && speed > limit_) first_ = SpeedViolation{t, speed};
    return s;
  }
  void declare_controls(const std::vector<ControlDecl>& controls) override { inner_->declare_controls(controls); }
  void re_anchor(const geometry::Pose& pose) override { inner_->re_anchor(pose); }
  const std::optional<SpeedViolation>& violation() const { return first_; }

 private:
  std::unique_ptr<PoseInput> inner_;
  double dt_, limit_;
  std::optional<SpeedViolation> first_;
};

/// How fast a demo may move the held vessel: a brisk hand, 2 m/s.
inline constexpr double kMaxHandSpeedCmPerS = 200;

}  // namespace pourlab::task
