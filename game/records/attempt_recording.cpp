#include "records/attempt_recording.hpp"

#include "core/digest.hpp"
#include "core/file_io.hpp"
#include "pourlab/version.hpp"
#include "records/attempt_id.hpp"
#include "task/replay_file.hpp"
#include "task/session_result.hpp"

namespace pourlab::records {

AttemptRecording::AttemptRecording(const task::Session& s, std::string trainee, std::string course) {
  attempt_.id = new_attempt_id();
  attempt_.trainee = std::move(trainee);
  attempt_.course = std::move(course);
  attempt_.started = iso8601_utc(std::chrono::system_clock::now());
  attempt_.task = s.task_file();
  attempt_.task_title = s.title();
  attempt_.task_sha256 = sha256_hex(read_file(s.task_path(), kMaxTaskFileBytes, "task file"));
  attempt_.input = s.input() ? s.input()->name() : std::string("none");
  attempt_.seed = s.seed();
  attempt_.engine = kVersion;
  curve_.observe(s.scene());
}

Attempt AttemptRecording::finish(const task::Session& s, const task::TaskScore& score, bool quit,
                                 std::string replay_bytes) {
  Attempt a = attempt_;
  curve_.finish(s.scene());
  a.duration_s = s.time();
  a.score = score.score;
  a.passed = score.passed;
  a.outcome = attempt_outcome(s.finish_reason(), quit);
  a.breakdown = task::breakdown_json(score.breakdown);
  a.ledger = task::ledger_json(s.world());
  a.curve = curve_.json(s.scene());
  a.replay = std::move(replay_bytes);
  return a;
}

std::string attempt_outcome(const std::string& finish_reason, bool quit) {
  if (quit) return kAbandoned;
  if (finish_reason == "task") return kFinished;
  if (finish_reason == "time") return kTimedOut;
  return kAbandoned;  // "frames" (a --frames cap) or "quit": stopped before the end
}

}  // namespace pourlab::records
