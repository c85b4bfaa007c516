#include "records/rescore.hpp"

#include <memory>

#include "core/errors.hpp"
#include "task/input_replay.hpp"
#include "task/replay_session.hpp"
#include "task/session_result.hpp"

namespace pourlab::records {

Rescored rescore_attempt(const Attempt& attempt, const std::string& replay_bytes,
                         const std::filesystem::path& task_file) {
  const std::string name = "attempt " + attempt.id;
  const task::Replay recording = task::decode_replay(replay_bytes, name);
  task::SessionOptions opts;
  opts.task = task_file.empty() ? task::locate_recorded_task(recording.header, name) : task_file;
  opts.seed = recording.header.seed;
  task::Session session(opts);
  if (session.world().def().dt != recording.header.dt)
    throw InputError(at(name, "recorded at another step than " + opts.task.string() + " takes"));
  auto input = std::make_unique<task::ReplayInput>(recording.samples, name, recording.header.controls);
  const task::ReplayInput& in = *input;
  session.set_input(std::move(input));
  // As `pourlab replay` does: a recording the trainee left ends where it was left.
  const std::string end_reason = recording.header.result.value("finished", std::string()) == "quit" ? "quit" : "frames";
  while (!session.finished() && !in.finished()) task::run_replay_slots(session, in, 600, end_reason);
  task::run_replay_slots(session, in, 0, end_reason);
  const task::TaskScore score = session.score();
  Rescored r;
  r.score = score.score;
  r.passed = score.passed;
  r.breakdown = task::breakdown_json(score.breakdown);
  r.ledger = task::ledger_json(session.world());
  r.task = session.task_file();
  return r;
}

}  // namespace pourlab::records
