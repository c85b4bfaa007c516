#include "records_test_support.hpp"

#include <sqlite3.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "records/attempt_id.hpp"

namespace pourlab::testing {

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("pourlab-records-" + name + "-" + records::new_attempt_id());
  std::filesystem::create_directories(dir);
  return dir;
}

records::Attempt sample_attempt(const std::string& trainee, const std::string& task, double score) {
  records::Attempt a;
  a.id = records::new_attempt_id();
  a.trainee = trainee;
  a.task = task;
  a.task_title = "Catch the stream";
  a.task_sha256 = std::string(64, 'a');
  a.started = "2026-12-18T10:00:00.000Z";
  a.duration_s = 20.5;
  a.input = "demo";
  a.seed = 18446744073709551615ull;  // the largest seed: stored in a signed column, read back whole
  a.score = score;
  a.passed = score >= 60;
  a.outcome = records::kTimedOut;
  a.breakdown = nlohmann::json::array({{{"name", "caught"}, {"points", score}, {"max", 100}}});
  a.ledger = {{"spilled", 2.5}};
  a.curve = {{"hz", 10}, {"t", {0, 0.1, 0.2}}, {"tilt_deg", {0, 10, 20}}};
  a.engine = "0.1.0";
  a.replay = std::string("replay bytes\0with a zero", 24);
  return a;
}

void sql(const std::filesystem::path& file, const std::string& text) {
  sqlite3* db = nullptr;
  if (sqlite3_open(file.c_str(), &db) != SQLITE_OK) {
    sqlite3_close(db);
    throw std::runtime_error("cannot open " + file.string());
  }
  char* err = nullptr;
  const int rc = sqlite3_exec(db, text.c_str(), nullptr, nullptr, &err);
  const std::string why = err ? err : "";
  sqlite3_free(err);
  sqlite3_close(db);
  if (rc != SQLITE_OK) throw std::runtime_error(file.string() + ": " + why);
}

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace pourlab::testing
