// The replay:FILE input (input_replay.hpp).
#include "task/input_replay.hpp"

namespace pourlab::task {

ReplayInput::ReplayInput(std::vector<InputSample> samples, std::string file, std::vector<ControlDecl> recorded)
    : samples_(std::move(samples)), file_(std::move(file)), recorded_(std::move(recorded)) {
  for (std::size_t i = 0; i < recorded_.size(); ++i) from_.push_back(static_cast<long>(i));
}

std::unique_ptr<ReplayInput> ReplayInput::open(const std::string& file) {
  Replay r = load_replay(file);
  return std::make_unique<ReplayInput>(std::move(r.samples), file, std::move(r.header.controls));
}

void ReplayInput::declare_controls(const std::vector<ControlDecl>& controls) {
  from_.clear();
  for (const auto& c : controls) {
    long col = -1;
    for (std::size_t i = 0; i < recorded_.size() && col < 0; ++i)
      if (recorded_[i] == c) col = static_cast<long>(i);
    from_.push_back(col);
  }
}

InputSample ReplayInput::sample(double /*t*/, const geometry::Pose& current) {
  // By order, not by t: a session calls once per step and, while an input is invalid,
  // once per paused step slot, so the n-th call of the replay is the n-th of the recording.
  if (next_ < samples_.size()) {
    InputSample s = samples_[next_++];
    std::vector<double> controls;
    for (long col : from_)
      controls.push_back(col >= 0 && static_cast<std::size_t>(col) < s.controls.size() ? s.controls[static_cast<std::size_t>(col)] : 0.0);
    s.controls = std::move(controls);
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
