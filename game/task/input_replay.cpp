// The replay:FILE input (input_replay.hpp).
#include "task/input_replay.hpp"

namespace pourlab::task {

ReplayInput::ReplayInput(std::vector<InputSample> samples, std::string file)
    : samples_(std::move(samples)), file_(std::move(file)) {}

std::unique_ptr<ReplayInput> ReplayInput::open(const std::string& file) {
  return std::make_unique<ReplayInput>(load_replay(file).samples, file);
}

InputSample ReplayInput::sample(double /*t*/, const geometry::Pose& current) {
  // By order, not by t: a session calls once per step and, while an input is invalid,
  // once per paused step slot, so the n-th call of the replay is the n-th of the recording.
  if (next_ < samples_.size()) {
    InputSample s = samples_[next_++];
    if (s.valid) {
      last_ = s.pose;
      have_last_ = true;
    } else {
      s.pose = have_last_ ? last_ : current;  // not used by the session; keep it harmless
    }
    return s;
  }
  InputSample s;
  s.pose = have_last_ ? last_ : current;
  s.message = "the replay has ended";
  return s;
}

}  // namespace pourlab::task
