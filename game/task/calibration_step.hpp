#pragma once
// The in-game calibration of the tracker (issue 6): three steps the trainee confirms with
// Enter, as `pourlab calibrate` does at the terminal -- hold the cup level and still; put
// it on mark A; put it on mark B -- each measured over `measure_s` seconds of records, then
// tracker::calibrate. Driven by the records themselves (their arrival times bound each
// measurement), so it never reads a clock or waits: the game calls update() every frame.
#include <string>

#include "tracker/tracker.hpp"

namespace pourlab::task {

class CalibrationStep {
 public:
  struct Options {
    tracker::CalibrationMarks targets;  // scene_a, scene_b: where the marks are in the scene
    Eigen::Matrix3d axes = tracker::Calibration{}.axes;  // the receiver's mounting
    double measure_s = 0.5;  // seconds of records averaged per step
    double fixed_gain = 0;   // > 0: keep this gain rather than fit it to the marks
  };
  enum class Phase { level, mark_a, mark_b, done, failed };

  CalibrationStep(const tracker::PoseSource& device, Options options);

  Phase phase() const { return phase_; }
  bool measuring() const { return measuring_; }
  /// What to tell the trainee now ("1/3: hold the cup level and still, then press Enter").
  std::string prompt() const;
  /// The live readout: where the receiver is, how many records were measured.
  std::string readout() const;
  /// Enter: measure the current step (ignored while measuring or when done); after a
  /// failure, start again from the first step.
  void confirm();
  /// Takes the newest record; ends a step's measurement once it spans measure_s.
  void update();
  const tracker::Calibration& result() const { return result_; }
  const std::string& error() const { return error_; }

 private:
  void finish_step();

  const tracker::PoseSource& device_;
  Options options_;
  Phase phase_ = Phase::level;
  bool measuring_ = false;
  std::uint64_t last_sequence_ = 0;
  tracker::Clock::time_point started_{};
  tracker::PoseAverage average_;
  tracker::CalibrationMarks marks_;
  tracker::Calibration result_;
  std::string error_;
  Eigen::Vector3d newest_ = Eigen::Vector3d::Zero();
  bool has_newest_ = false;
};

}  // namespace pourlab::task
