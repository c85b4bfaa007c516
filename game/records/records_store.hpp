#pragma once
// The records database (docs/records.md): an SQLite file of attempts, in WAL mode, versioned
// with PRAGMA user_version and migrated forward on open (records_schema.hpp). Opening checks
// before it writes a byte: a file that is not a Pourlab records database, is corrupt,
// read-only, or from a newer version is refused with an InputError naming it (exit 2), and
// left untouched. Each attempt is written in one transaction; a writer that finds the
// database busy (another station process recording) waits and retries, so both land.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "records/attempt.hpp"

namespace pourlab::records {

class Db;

/// Which attempts a query returns (empty fields match all).
struct AttemptFilter {
  std::string trainee;  // exact name
  std::string task;     // the task's file name, its base name (catch.lua) or stem (catch)
  std::string course;
  bool with_curve = false;   // load the pour curve too (the report's attempt pages)
};

class RecordsStore {
 public:
  /// For writing: creates the file (and its folder) when missing, migrates an older one.
  static RecordsStore open_for_writing(const std::filesystem::path& path);
  /// For reading: a missing file reads as no attempts and is not created. An older version is
  /// read as it is (not migrated), so reading never writes.
  static RecordsStore open_for_reading(const std::filesystem::path& path);

  RecordsStore(RecordsStore&&) noexcept;
  RecordsStore& operator=(RecordsStore&&) noexcept;
  ~RecordsStore();

  const std::filesystem::path& path() const { return path_; }
  /// The file's schema version (0 when there is no file).
  int schema_version() const { return version_; }

  /// Adds one attempt in one transaction (retrying while busy). Returns false, adding
  /// nothing, when an attempt with its id is already there.
  bool add(const Attempt& a);
  /// Adds every attempt whose id is not there yet, all in one transaction (a merge is all or
  /// nothing). Returns how many were added.
  std::size_t add_all(const std::vector<Attempt>& attempts);
  /// Attempts matching `f`, oldest first, without their replay bytes.
  std::vector<Attempt> attempts(const AttemptFilter& f = {}) const;
  /// The replay bytes of attempt `id` (InputError when there is none).
  std::string replay_bytes(const std::string& id) const;
  /// The pour curve of attempt `id` (an empty object when there is none).
  nlohmann::json curve(const std::string& id) const;
  /// Every attempt of `trainee` with its pour curve's JSON text, oldest first, from one query
  /// (the report: one statement per trainee, not one per attempt, and no more than one
  /// curve parsed at a time).
  void each_curve(const std::string& trainee,
                  const std::function<void(const std::string& id, const std::string& curve_text)>& fn) const;
  /// Trainee names, sorted, each once.
  std::vector<std::string> trainees() const;
  /// Changes the recorded result of attempt `id` (records rescore --apply).
  void update_result(const std::string& id, double score, bool passed, const nlohmann::json& breakdown,
                     const nlohmann::json& ledger);

 private:
  RecordsStore(std::filesystem::path path, std::unique_ptr<Db> db, int version);
  std::filesystem::path path_;
  std::unique_ptr<Db> db_;
  int version_ = 0;
};

/// The default records file: $POURLAB_RECORDS, else $XDG_DATA_HOME/pourlab/records.sqlite,
/// else ~/.local/share/pourlab/records.sqlite.
std::filesystem::path default_records_path();

}  // namespace pourlab::records
