// Formatting a task's score for --json and for people.
#include "task/task_score.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pourlab::task {

nlohmann::json breakdown_json(const std::vector<BreakdownItem>& items) {
  auto out = nlohmann::json::array();
  for (const auto& it : items) {
    nlohmann::json j;
    j["what"] = it.what;
    if (it.value) j["value"] = *it.value;
    if (!it.unit.empty()) j["unit"] = it.unit;
    if (it.points) j["points"] = *it.points;
    if (it.max) j["max"] = *it.max;
    if (!it.note.empty()) j["note"] = it.note;
    if (!it.hint.empty()) j["hint"] = it.hint;
    out.push_back(std::move(j));
  }
  return out;
}

std::vector<std::string> breakdown_lines(const std::vector<BreakdownItem>& items) {
  std::size_t width = 0;
  for (const auto& it : items) width = std::max(width, it.what.size());
  std::vector<std::string> lines;
  for (const auto& it : items) {
    char buf[96];
    std::string line = "  " + it.what + std::string(width - it.what.size() + 2, ' ');
    if (it.value) {
      // Small quantities (a ratio of 0.25) keep their digits; volumes read to 0.1 cc.
      std::snprintf(buf, sizeof buf, std::abs(*it.value) < 10 ? "%10.2f %-6s" : "%10.1f %-6s", *it.value,
                    it.unit.c_str());
      line += buf;
    } else {
      line += std::string(18, ' ');
    }
    if (it.points && it.max) {
      std::snprintf(buf, sizeof buf, " %5.1f/%-4.0f", *it.points, *it.max);
      line += buf;
    } else if (it.points) {
      std::snprintf(buf, sizeof buf, " %5.1f     ", *it.points);
      line += buf;
    }
    if (!it.note.empty()) line += "  " + it.note;
    lines.push_back(std::move(line));
  }
  return lines;
}

}  // namespace pourlab::task
