#pragma once
// The `replay:FILE` input: a recorded session's samples handed back one per call, in the
// order they were recorded, so the session sees exactly the doubles it saw when recorded
// (and pauses where it paused: an invalid sample, a tracker lost, is replayed as invalid).
// Past the last sample it holds the last recorded pose and says so in `message`, so a task
// revised to run longer (replay --task) still ends instead of waiting for a hand that is gone.
#include <memory>
#include <string>
#include <vector>

#include "task/input.hpp"
#include "task/replay_file.hpp"

namespace pourlab::task {

class ReplayInput : public PoseInput {
 public:
  /// `file` names the source in name() ("replay:FILE"); `recorded` the controls the samples
  /// carry (the header's), matched by name to the ones the task declares.
  ReplayInput(std::vector<InputSample> samples, std::string file, std::vector<ControlDecl> recorded = {});
  /// Loads FILE (throws InputError for a missing or bad file).
  static std::unique_ptr<ReplayInput> open(const std::string& file);

  std::string name() const override { return "replay:" + file_; }
  InputSample sample(double t, const geometry::Pose& current) override;
  /// A recorded control feeds the declared one of the same name; one the recording lacks
  /// reads 0 (a task revised to declare a new control, replayed with --task).
  void declare_controls(const std::vector<ControlDecl>& controls) override;
  /// Steps past the slot's sample (the session asked for none: no vessel was held).
  void skip() override {
    if (next_ < samples_.size()) ++next_;
  }

  /// Samples handed out so far, and whether all have been.
  long position() const { return static_cast<long>(next_); }
  bool finished() const { return next_ >= samples_.size(); }
  long size() const { return static_cast<long>(samples_.size()); }

 private:
  std::vector<InputSample> samples_;
  std::string file_;
  std::size_t next_ = 0;
  std::vector<ControlDecl> recorded_;
  std::vector<long> from_;  // per declared control, its recorded column, or -1
  bool have_last_ = false;
  geometry::Pose last_;  // the last valid pose handed out
};

}  // namespace pourlab::task
