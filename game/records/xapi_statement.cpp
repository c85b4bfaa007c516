#include "records/xapi_statement.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace pourlab::records {
namespace {

std::string percent_encoded(const std::string& text) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (const unsigned char c : text) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 0xF];
    }
  }
  return out;
}

std::string trimmed(std::string home) {
  while (!home.empty() && home.back() == '/') home.pop_back();
  return home;
}

nlohmann::json verb(const char* id, const char* word) {
  return {{"id", id}, {"display", {{"en-US", word}}}};
}

}  // namespace

std::string xapi_activity_iri(const std::string& task, const std::string& home_page) {
  return trimmed(home_page) + "/exercises/" + percent_encoded(std::filesystem::path(task).stem().string());
}

std::string iso8601_duration(double seconds) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "PT%.2fS", std::isfinite(seconds) && seconds > 0 ? seconds : 0.0);
  return buf;
}

nlohmann::json xapi_statement(const Attempt& a, const std::string& home_page) {
  const std::string home = trimmed(home_page);
  const std::string ext = home + "/xapi/extensions/";
  const bool ran_to_end = a.outcome != kAbandoned;
  const nlohmann::json v = !ran_to_end ? verb("http://adlnet.gov/expapi/verbs/attempted", "attempted")
                           : a.passed  ? verb("http://adlnet.gov/expapi/verbs/passed", "passed")
                                       : verb("http://adlnet.gov/expapi/verbs/failed", "failed");
  const double score = std::isfinite(a.score) ? std::clamp(a.score, 0.0, 100.0) : 0.0;
  nlohmann::json result = {
      {"score", {{"scaled", score / 100.0}, {"raw", score}, {"min", 0}, {"max", 100}}},
      {"completion", ran_to_end},
      {"duration", iso8601_duration(a.duration_s)},
      {"extensions",
       {{ext + "breakdown", a.breakdown},
        {ext + "spilled-cc", a.ledger.value("spilled", 0.0)},
        {ext + "outcome", a.outcome}}}};
  if (ran_to_end) result["success"] = a.passed;
  return {
      {"id", a.id},
      {"actor", {{"objectType", "Agent"}, {"name", a.trainee}, {"account", {{"homePage", home}, {"name", a.trainee}}}}},
      {"verb", v},
      {"object",
       {{"objectType", "Activity"},
        {"id", xapi_activity_iri(a.task, home)},
        {"definition",
         {{"name", {{"en-US", a.task_title}}},
          {"type", "http://adlnet.gov/expapi/activities/assessment"}}}}},
      {"result", std::move(result)},
      {"context",
       {{"platform", "Pourlab " + a.engine},
        {"extensions",
         {{ext + "task-file", a.task},
          {ext + "task-sha256", a.task_sha256},
          {ext + "input", a.input},
          {ext + "seed", std::to_string(a.seed)}}}}},
      {"timestamp", a.started}};
}

}  // namespace pourlab::records
