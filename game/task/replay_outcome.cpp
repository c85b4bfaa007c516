// Comparing results of a session and of its replay (replay_outcome.hpp).
#include "task/replay_outcome.hpp"

namespace pourlab::task {
namespace {

// What the simulation decides. "task" (the file's name) is left out: a replay under
// --task names another file and still scores the same motion.
constexpr const char* kOutcome[] = {"score", "passed", "breakdown", "ledger", "vessels",
                                    "state_hash", "steps", "time", "finished"};
constexpr const char* kWallClock[] = {"sim_ms_per_step", "script_ms_per_step"};

std::string show(const nlohmann::json* v) { return v ? v->dump() : "(none)"; }

void diff(const std::string& path, const nlohmann::json* a, const nlohmann::json* b, std::vector<std::string>& out) {
  if (a && b && a->is_object() && b->is_object()) {
    for (const auto& [key, value] : a->items()) {
      const auto it = b->find(key);
      diff(path.empty() ? key : path + "." + key, &value, it == b->end() ? nullptr : &*it, out);
    }
    for (const auto& [key, value] : b->items()) {
      if (!a->contains(key)) diff(path.empty() ? key : path + "." + key, nullptr, &value, out);
    }
    return;
  }
  // Numbers compare by value (100 and 100.0 are the same score), everything else exactly.
  if (a && b && *a == *b) return;
  out.push_back(path + ": " + show(a) + " -> " + show(b));
}

}  // namespace

nlohmann::json replay_outcome(const nlohmann::json& result) {
  nlohmann::json out = nlohmann::json::object();
  if (!result.is_object()) return out;
  for (const char* key : kOutcome) {
    const auto it = result.find(key);
    if (it != result.end()) out[key] = *it;
  }
  return out;
}

nlohmann::json recordable_result(nlohmann::json result) {
  if (result.is_object())
    for (const char* key : kWallClock) result.erase(key);
  return result;
}

std::vector<std::string> outcome_differences(const nlohmann::json& before, const nlohmann::json& after) {
  std::vector<std::string> out;
  const nlohmann::json a = replay_outcome(before), b = replay_outcome(after);
  diff("", &a, &b, out);
  return out;
}

}  // namespace pourlab::task
