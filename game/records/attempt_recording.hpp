#pragma once
// Recording an attempt as it is played (`pourlab play TASK --trainee NAME`): made when the
// session starts (the start time, the task file's SHA-256), told of every step (the pour
// curve), and turned into an Attempt when the session ends, with the replay's bytes. The
// play command then adds it to the records in one transaction (records_store.hpp).
#include <chrono>
#include <string>

#include "records/attempt.hpp"
#include "records/pour_curve.hpp"
#include "task/session.hpp"
#include "task/task_score.hpp"

namespace pourlab::records {

class AttemptRecording {
 public:
  /// Reads the task file for its digest (InputError when it cannot be read).
  AttemptRecording(const task::Session& session, std::string trainee, std::string course = {});

  /// From the session's step hook: samples the pour curve.
  void on_step(const task::Session& session) { curve_.observe(session.scene()); }
  /// The attempt, once the session has ended and been scored. `quit`: the trainee left it.
  Attempt finish(const task::Session& session, const task::TaskScore& score, bool quit, std::string replay_bytes);

 private:
  Attempt attempt_;
  PourCurveSampler curve_;
};

/// kFinished, kTimedOut or kAbandoned for a session's finish_reason() and whether the
/// trainee left it.
std::string attempt_outcome(const std::string& finish_reason, bool quit);

}  // namespace pourlab::records
