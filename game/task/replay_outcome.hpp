#pragma once
// What a replay must reproduce, and how two results differ. A session's result (the object
// `pourlab play --json` prints) mixes what the simulation decided -- score, passed,
// breakdown, ledger, state hash, steps, time, how it ended -- with what the machine decided:
// wall-clock timings, frames presented, the input's name. Only the first kind is compared,
// so "matches" means the same simulation, bit for bit (the state hash), and the same verdict.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace pourlab::task {

/// The fields of a result a replay must reproduce (a missing one stays missing).
nlohmann::json replay_outcome(const nlohmann::json& result);

/// A result as a recording keeps it: without the wall-clock timings, which differ on every
/// run and would make every re-recording of the suite a diff.
nlohmann::json recordable_result(nlohmann::json result);

/// One line per leaf that differs between two outcomes, by dotted path, e.g.
/// "score: 87.5 -> 85.25", "ledger.spilled: 3 -> 4.5", "state_hash: 1f.. -> 9a.."; a field
/// on one side only reads "(none)" on the other. Empty when they match.
std::vector<std::string> outcome_differences(const nlohmann::json& before, const nlohmann::json& after);

}  // namespace pourlab::task
