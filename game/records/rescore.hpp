#pragma once
// Re-scoring a stored attempt (`pourlab records rescore`): its replay's samples played again
// into a session of the task -- the recorded task file, or a revised one -- and the new
// result set beside the recorded one. Nothing is changed here; the caller decides.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "records/attempt.hpp"

namespace pourlab::records {

struct Rescored {
  double score = 0;
  bool passed = false;
  nlohmann::json breakdown, ledger;
  std::string task;         // the task file it was scored under, as the session names it
};

/// Plays `replay_bytes` (the attempt's stored replay) under `task_file`, or, when that is
/// empty, under the task the replay names (found as `pourlab replay` finds it). Throws
/// InputError for a bad replay or a task that cannot be loaded or has another step.
Rescored rescore_attempt(const Attempt& attempt, const std::string& replay_bytes,
                         const std::filesystem::path& task_file);

}  // namespace pourlab::records
