#pragma once
// The result of a session as `pourlab play --json` prints it (and `pourlab replay --json`
// repeats it): task, score, passed, breakdown, ledger, frames, sim_ms_per_step, plus what
// identifies the run (seed, input, task hash, state hash, steps, time, how it ended).
#include <nlohmann/json.hpp>

#include <string>

#include "task/session.hpp"
#include "task/task_score.hpp"

namespace pourlab::task {

/// The ledger in cc: emitted, initial, in_vessels, in_flight, drained, spilled, caught,
/// poured, error, and by_kind = {kind = {...}}.
nlohmann::json ledger_json(const liquid::World& world);

/// The whole result object. `frames` is what the caller presented (or ran headless).
nlohmann::json session_json(const Session& session, const TaskScore& score, long frames);

/// The human report: a verdict line, the breakdown, the ledger.
std::string session_report(const Session& session, const TaskScore& score, long frames);

}  // namespace pourlab::task
