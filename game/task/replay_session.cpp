// A recording and a session together (replay_session.hpp).
#include "task/replay_session.hpp"

#include <algorithm>

#include "core/errors.hpp"
#include "core/text_quote.hpp"
#include "liquid/liquid.hpp"
#include "pourlab/version.hpp"
#include "task/data_dir.hpp"

namespace pourlab::task {

ReplayHeader replay_header(const Session& s) {
  ReplayHeader h;
  h.engine = kVersion;
  h.task_file = s.task_file();
  h.task_hash = s.task_hash();
  h.seed = s.seed();
  h.input = s.input() ? s.input()->name() : "none";
  h.dt = s.world().def().dt;
  h.controls = s.controls();
  return h;
}

std::filesystem::path locate_recorded_task(const ReplayHeader& h, const std::string& replay_name) {
  const std::filesystem::path named(h.task_file);
  std::error_code ec;
  if (std::filesystem::is_regular_file(named, ec)) return named;
  // A relative name ("scripts/tasks/catch.lua") is one of the shipped exercises' paths
  // under the data folder, as the recording session named it.
  const std::filesystem::path data = data_dir();
  if (named.is_relative()) {
    const auto shipped = data / named;
    if (std::filesystem::is_regular_file(shipped, ec)) return shipped;
  }
  throw InputError(at(replay_name, "the recorded task " + quote(h.task_file, 200) +
                                       " is not found (looked in the working directory and in " +
                                       quote(data.string(), 200) + "); name a task file with --task"));
}

long run_replay_slots(Session& s, const ReplayInput& input, long slots, const std::string& end_reason) {
  long run = 0;
  // In chunks, so the int of run_steps never overflows and the session's finish is seen.
  while (run < slots && !s.finished() && !input.finished()) {
    const long chunk = std::min<long>({slots - run, input.size() - input.position(), 1L << 20});
    const long before = input.position();
    s.run_steps(static_cast<int>(chunk));
    run += input.position() - before;
  }
  if (input.finished() && !s.finished()) s.end(end_reason);
  return run;
}

}  // namespace pourlab::task
