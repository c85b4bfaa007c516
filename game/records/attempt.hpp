#pragma once
// One attempt at an exercise as the records keep it (docs/records.md, "Schema"): who, which
// task (file name, title, SHA-256 of the file's bytes), when (UTC, ISO 8601) and for how long,
// how it was played (input, seed), how it ended, the result (score, passed, breakdown,
// ledger), the pour curve, and the replay's bytes, so it can be replayed and re-scored later
// even where the station that recorded it is gone.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

namespace pourlab::records {

/// How an attempt ended: the task finished it, its time ran out, or the trainee left it
/// (esc, a closed window, a --frames cap) -- abandoned attempts are kept, marked so.
inline constexpr const char* kFinished = "finished";
inline constexpr const char* kTimedOut = "timed_out";
inline constexpr const char* kAbandoned = "abandoned";

/// What the replay's signature said when the attempt was recorded here or merged in
/// (attempt_signing.hpp; docs/records.md, "Signing"): made with this station's key over
/// exactly these bytes; unsigned or changed since; or signed with a key this station does
/// not hold (another installation's: cannot tell).
inline constexpr const char* kSignatureValid = "valid";
inline constexpr const char* kSignatureInvalid = "invalid";
inline constexpr const char* kSignatureUnknownKey = "unknown_key";

struct Attempt {
  std::string id;           // a UUID (version 4), the attempt's identity across stations
  std::string trainee;      // as typed (trainee_name.hpp checks it)
  std::string task;         // the task file's name as the session named it (scripts/tasks/catch.lua)
  std::string task_title;
  std::string task_sha256;  // of the task file's bytes
  std::string started;      // UTC, ISO 8601: 2026-12-18T11:30:05.250Z
  double duration_s = 0;    // simulated time played (equal to wall time in a window, less pauses)
  std::string input;        // demo, mouse, gamepad, tracker:PORT, replay:FILE
  std::uint64_t seed = 0;
  double score = 0;         // 0..100
  bool passed = false;
  std::string outcome;      // kFinished, kTimedOut or kAbandoned
  nlohmann::json breakdown = nlohmann::json::array();
  nlohmann::json ledger = nlohmann::json::object();
  /// pour_curve.hpp's object: t, tilt, spilled, and each vessel's volume per kind.
  nlohmann::json curve = nlohmann::json::object();
  std::string engine;       // pourlab version that recorded it
  std::string course;       // the course it was played in; empty for none (schema 2)
  std::string signature = kSignatureInvalid;  // kSignature*: the replay's signature, checked (schema 3)
  std::string replay;       // the replay file's bytes (docs/replay-format.md); may be left
                            // unloaded by queries that do not need it
};

/// The attempt as `records --json` shows it (without curve and replay bytes).
nlohmann::json attempt_summary_json(const Attempt& a);
/// The `signed` field of `records --json`: true, false or "unknown key" (as `pourlab replay
/// --json` says of a replay file).
nlohmann::json signed_json(const std::string& signature);

}  // namespace pourlab::records
