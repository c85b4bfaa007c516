#include "records/records_schema.hpp"

namespace pourlab::records {

const std::vector<std::string>& migrations() {
  static const std::vector<std::string> all = {
      // 1: attempts, and their replays apart (a listing of thousands of attempts reads no
      // replay bytes).
      R"sql(
CREATE TABLE attempts (
  id TEXT PRIMARY KEY NOT NULL,
  trainee TEXT NOT NULL,
  task TEXT NOT NULL,
  task_title TEXT NOT NULL,
  task_sha256 TEXT NOT NULL,
  started TEXT NOT NULL,
  duration_s REAL NOT NULL,
  input TEXT NOT NULL,
  seed INTEGER NOT NULL,
  score REAL NOT NULL,
  passed INTEGER NOT NULL,
  outcome TEXT NOT NULL,
  breakdown TEXT NOT NULL,
  ledger TEXT NOT NULL,
  curve TEXT NOT NULL,
  engine TEXT NOT NULL
);
CREATE TABLE replays (
  attempt TEXT PRIMARY KEY NOT NULL REFERENCES attempts(id),
  bytes BLOB NOT NULL
);
)sql",
      // 2: the course an attempt was played in, and an index for the per-trainee queries of
      // records --trainee and the report.
      R"sql(
ALTER TABLE attempts ADD COLUMN course TEXT NOT NULL DEFAULT '';
CREATE INDEX attempts_by_trainee ON attempts(trainee, task, started);
)sql",
      // 3: what the replay's signature said when the attempt was recorded or merged in
      // (valid, invalid, unknown_key). Attempts before it were stored with unsigned replays,
      // which is what 'invalid' says of them (no signature: nothing proves who wrote it).
      R"sql(
ALTER TABLE attempts ADD COLUMN signature TEXT NOT NULL DEFAULT 'invalid';
)sql",
  };
  return all;
}

int schema_version() { return static_cast<int>(migrations().size()); }

}  // namespace pourlab::records
