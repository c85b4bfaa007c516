#pragma once
// What a task's score(scene) returns, once checked: a score in 0..100, whether the trainee
// passed, and the breakdown of measured quantities (cc, seconds) beside the points each
// earned (scripts/README.md, "score").
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace pourlab::task {

struct BreakdownItem {
  std::string what;               // "distance from the mark"
  std::optional<double> value;    // the measured quantity, e.g. 12.3
  std::string unit;               // "cc", "s", "cc/s", ...
  std::optional<double> points;   // what it earned
  std::optional<double> max;      // out of
  std::string note;               // "12 cc over the 200 cc mark"
  std::string hint;               // how to do better: "slow down earlier" (empty: none given)
};

struct TaskScore {
  double score = 0;  // 0..100
  bool passed = false;
  std::vector<BreakdownItem> breakdown;
};

/// The breakdown as a JSON array of objects (absent optionals are left out).
nlohmann::json breakdown_json(const std::vector<BreakdownItem>& items);

/// Human lines: "  distance from the mark   3.1 cc    42.1/45   3 cc over the 200 cc mark".
std::vector<std::string> breakdown_lines(const std::vector<BreakdownItem>& items);

}  // namespace pourlab::task
