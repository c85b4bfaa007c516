#pragma once
// Records a session as it is played (`pourlab play --record FILE`): the session's per-step
// hook hands every pose the world was given to record_step(), every invalid sample (tracker
// lost: the session paused) to record_lost(); at the end finish() adds the result and the
// Replay is saved. Samples stay in memory until then (a 10-minute session at 120 steps/s is
// 72,000 samples, about 4 MB), so a session that ends in an error leaves no half file.
#include <string>
#include <vector>

#include "task/input.hpp"
#include "task/replay_file.hpp"

namespace pourlab::task {

class Recorder {
 public:
  /// `header` without its result (finish() fills that in).
  explicit Recorder(ReplayHeader header);

  /// The hook: step is the simulation step's index (0, 1, 2, ...), pose what the world was
  /// given for it, controls the declared controls' values (header.controls' order). Throws std::logic_error when a step is skipped or repeated (a session bug
  /// that would make the recording unreplayable).
  void record_step(long step, const geometry::Pose& pose, const std::vector<double>& controls = {});
  /// An invalid sample: the session paused instead of stepping.
  void record_lost(const std::string& message);
  /// A pause of `seconds` (wall clock) before the next sample; ignored when not > 0.
  void record_pause(double seconds);
  /// The age of the pose a frame showed, ms, after the samples so far (docs/replay-format.md,
  /// "Pose ages"); ignored when not finite or negative.
  void record_pose_age(double ms);
  /// Either of the above, by the sample's validity; `step` is ignored when invalid.
  void record(long step, const InputSample& sample);

  long steps() const { return steps_; }
  /// The recording with the session's result (the object `play --json` prints).
  Replay finish(nlohmann::json result) const;
  /// finish() then save_replay(), signed by `sign` when given (task/signing.hpp).
  void save(const std::string& path, nlohmann::json result,
            const std::function<std::string(std::string_view)>& sign = {}) const;

 private:
  Replay replay_;
  long steps_ = 0;
};

}  // namespace pourlab::task
