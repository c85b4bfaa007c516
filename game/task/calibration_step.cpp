// The in-game calibration's steps (calibration_step.hpp).
#include "task/calibration_step.hpp"

#include <cstdio>

#include "core/angles.hpp"
#include "core/errors.hpp"

namespace pourlab::task {

CalibrationStep::CalibrationStep(const tracker::PoseSource& device, Options options)
    : device_(device), options_(std::move(options)) {
  marks_.scene_a = options_.targets.scene_a;
  marks_.scene_b = options_.targets.scene_b;
  // Records that came before the first Enter are not part of any step.
  if (const auto s = device_.latest()) last_sequence_ = s->sequence;
}

std::string CalibrationStep::prompt() const {
  char b[200];
  switch (phase_) {
    case Phase::level:
      return measuring_ ? "1/3: measuring -- keep the cup level and still"
                        : "1/3: hold the cup level (upright) and still, then press Enter";
    case Phase::mark_a:
      std::snprintf(b, sizeof b, "2/3: %s the cup on mark A (left; in the scene at %.0f, %.0f, %.0f cm)%s",
                    measuring_ ? "measuring -- keep" : "put", marks_.scene_a.x(), marks_.scene_a.y(),
                    marks_.scene_a.z(), measuring_ ? "" : ", then press Enter");
      return b;
    case Phase::mark_b:
      std::snprintf(b, sizeof b, "3/3: %s the cup on mark B (right; in the scene at %.0f, %.0f, %.0f cm)%s",
                    measuring_ ? "measuring -- keep" : "put", marks_.scene_b.x(), marks_.scene_b.y(),
                    marks_.scene_b.z(), measuring_ ? "" : ", then press Enter");
      return b;
    case Phase::done:
      std::snprintf(b, sizeof b, "calibrated: gain %.3g, source heading %.1f deg", result_.gain,
                    result_.yaw / kDegree);
      return b;
    case Phase::failed:
      return "calibration failed: " + error_ + " -- press Enter to start again";
  }
  return {};
}

std::string CalibrationStep::readout() const {
  if (device_.state() != tracker::LinkState::streaming) return "tracker: " + device_.status().message;
  if (!has_newest_) return "tracker: waiting for a record";
  char b[160];
  std::snprintf(b, sizeof b, "receiver at %.1f, %.1f, %.1f cm (tracker frame)%s", newest_.x(), newest_.y(),
                newest_.z(), measuring_ ? (", " + std::to_string(average_.count()) + " records").c_str() : "");
  return b;
}

void CalibrationStep::confirm() {
  if (phase_ == Phase::failed) {
    phase_ = Phase::level;
    error_.clear();
    return;
  }
  if (measuring_ || phase_ == Phase::done) return;
  measuring_ = true;
  average_ = {};
  started_ = {};
}

void CalibrationStep::update() {
  const auto s = device_.latest();
  if (!s || s->sequence == last_sequence_) return;
  last_sequence_ = s->sequence;
  newest_ = s->record.position_cm();
  has_newest_ = true;
  if (!measuring_) return;
  if (device_.state() != tracker::LinkState::streaming) {  // lost mid-step: measure again
    average_ = {};
    started_ = {};
    return;
  }
  if (average_.count() == 0) started_ = s->arrival;
  average_.add(s->record);
  if (std::chrono::duration<double>(s->arrival - started_).count() >= options_.measure_s) finish_step();
}

void CalibrationStep::finish_step() {
  measuring_ = false;
  switch (phase_) {
    case Phase::level:
      marks_.level = average_.attitude();
      phase_ = Phase::mark_a;
      return;
    case Phase::mark_a:
      marks_.mark_a = average_.position();
      phase_ = Phase::mark_b;
      return;
    case Phase::mark_b:
      marks_.mark_b = average_.position();
      try {
        result_ = tracker::calibrate(marks_, options_.axes, options_.fixed_gain);
        phase_ = Phase::done;
      } catch (const InputError& e) {  // marks too close, one above the other
        error_ = e.what();
        phase_ = Phase::failed;
      }
      return;
    case Phase::done:
    case Phase::failed:
      return;
  }
}

}  // namespace pourlab::task
