// Recording a session (recorder.hpp).
#include "task/recorder.hpp"

#include <cmath>
#include <stdexcept>

namespace pourlab::task {

Recorder::Recorder(ReplayHeader header) { replay_.header = std::move(header); }

void Recorder::record_step(long step, const geometry::Pose& pose, const std::vector<double>& controls) {
  if (step != steps_) {
    throw std::logic_error("recorder: step " + std::to_string(step) + " given, expected " +
                           std::to_string(steps_) + " (every step must be recorded, in order)");
  }
  InputSample s;
  s.pose = pose;
  s.controls = controls;
  replay_.samples.push_back(std::move(s));
  ++steps_;
}

void Recorder::record_lost(const std::string& message) {
  InputSample s;
  s.valid = false;
  s.message = message;
  replay_.samples.push_back(std::move(s));
}

void Recorder::record_pause(double seconds) {
  if (!(seconds > 0) || !std::isfinite(seconds)) return;
  replay_.pauses.push_back({static_cast<long>(replay_.samples.size()), seconds});
}

void Recorder::record_pose_age(double ms) {
  if (!(ms >= 0) || !std::isfinite(ms)) return;
  replay_.pose_ages.push_back({static_cast<long>(replay_.samples.size()), ms});
}

void Recorder::record(long step, const InputSample& sample) {
  if (sample.valid) {
    record_step(step, sample.pose, sample.controls);
  } else {
    record_lost(sample.message);
  }
}

Replay Recorder::finish(nlohmann::json result) const {
  Replay r = replay_;
  r.header.result = std::move(result);
  return r;
}

void Recorder::save(const std::string& path, nlohmann::json result,
                    const std::function<std::string(std::string_view)>& sign) const {
  save_replay(finish(std::move(result)), path, sign);
}

}  // namespace pourlab::task
