// The records database (records_store.hpp): the checks on open, migrations, and the queries.
#include "records/records_store.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "core/errors.hpp"
#include "core/file_io.hpp"
#include "core/text_quote.hpp"
#include "records/records_schema.hpp"
#include "records/sqlite_db.hpp"

namespace pourlab::records {
namespace {

namespace fs = std::filesystem;

// Files up to this size get PRAGMA quick_check on every open (a few ms per MB); a larger one
// is checked by SQLite page by page as it is read (docs/records.md, "Damaged files").
constexpr std::uintmax_t kQuickCheckBytes = 256u << 20;

// A writer waits this long for another process's transaction, then retries the whole
// transaction a few times: two stations' processes recording at once both land.
constexpr int kBusyTimeoutMs = 5000;
constexpr int kBusyRetries = 6;

[[noreturn]] void refuse(const fs::path& path, const std::string& why) {
  throw InputError(at(quote(path.string(), 200), why + "; the file was left as it is"));
}

// What the first bytes say: an SQLite 3 file or not.
bool has_sqlite_header(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[16] = {};
  in.read(magic, sizeof magic);
  return in.gcount() == 16 && std::string(magic, 16) == std::string("SQLite format 3\0", 16);
}

// Writable by us, and not marked read-only: the mode bits count even for root (whom access()
// lets write anything), because a file made read-only by a person is meant to stay as it is.
bool writable(const fs::path& path) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  const auto perms = fs::status(path, ec).permissions();
  if (ec || (perms & (fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write)) == fs::perms::none)
    return false;
  return ::access(path.c_str(), W_OK) == 0 && ::access(dir.c_str(), W_OK) == 0;
}

// Runs `body` in one BEGIN IMMEDIATE ... COMMIT transaction, retrying it while the database
// stays busy past the timeout; anything else rolls back and is thrown.
template <class Body>
void in_transaction(Db& db, Body&& body) {
  for (int attempt = 0;; ++attempt) {
    try {
      db.exec("BEGIN IMMEDIATE");
      body();
      db.exec("COMMIT");
      return;
    } catch (const BusyError&) {
      if (!sqlite3_get_autocommit(db.handle())) sqlite3_exec(db.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
      if (attempt >= kBusyRetries) throw;
      std::this_thread::sleep_for(std::chrono::milliseconds(50 * (attempt + 1)));
    } catch (...) {
      if (!sqlite3_get_autocommit(db.handle())) sqlite3_exec(db.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
      throw;
    }
  }
}

// Checks an existing file is a Pourlab records database this build can use, writing nothing.
// Returns its schema version (0: an SQLite file with nothing in it yet, e.g. one whose first
// transaction was killed).
int check_existing(Db& db, const fs::path& path) {
  std::int64_t app = 0, version = 0, tables = 0;
  // The three in one read transaction, so one snapshot: another process may be creating
  // the file's schema meanwhile, and reads apart could see its id from before that
  // transaction and its version from after ("another program's", and the attempt lost).
  const auto rollback = [&] {
    if (!sqlite3_get_autocommit(db.handle())) sqlite3_exec(db.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
  };
  try {
    db.exec("BEGIN");
    app = db.integer("PRAGMA application_id");
    version = db.integer("PRAGMA user_version");
    tables = db.integer("SELECT count(*) FROM sqlite_master");
    db.exec("COMMIT");
  } catch (const BusyError&) {
    rollback();
    throw;
  } catch (const InputError&) {
    rollback();
    refuse(path, "is corrupt: SQLite cannot read its schema");
  }
  if (app == 0 && version == 0 && tables == 0) return 0;
  if (app != kApplicationId) refuse(path, "is an SQLite database of another program, not Pourlab's records");
  if (version > schema_version())
    refuse(path, "was written by a newer Pourlab (records schema " + std::to_string(version) +
                     "; this one reads up to " + std::to_string(schema_version()) + ")");
  if (version < 1) refuse(path, "is not a Pourlab records database (no schema version)");
  std::error_code ec;
  if (fs::file_size(path, ec) <= kQuickCheckBytes) {
    std::string verdict;
    try {
      verdict = db.text("PRAGMA quick_check(1)");
    } catch (const BusyError&) {
      throw;
    } catch (const InputError&) {
      verdict = "unreadable pages";
    }
    if (verdict != "ok") refuse(path, "is corrupt (" + escaped(verdict, 120) + ")");
  }
  return static_cast<int>(version);
}

// Brings the file to this build's schema, in one transaction (the version is read again
// inside it: another process may have migrated it meanwhile).
int migrate(Db& db) {
  int version = 0;
  in_transaction(db, [&] {
    version = static_cast<int>(db.integer("PRAGMA user_version"));
    if (version == 0) db.exec("PRAGMA application_id = " + std::to_string(kApplicationId));
    const auto& steps = migrations();
    for (; version < schema_version(); ++version) db.exec(steps[static_cast<std::size_t>(version)]);
    db.exec("PRAGMA user_version = " + std::to_string(version));
  });
  return version;
}

void set_busy_timeout(Db& db) { sqlite3_busy_timeout(db.handle(), kBusyTimeoutMs); }

// WAL mode, so a reader never blocks a writer and a killed writer loses only its own
// transaction; FULL sync: a committed attempt survives a power cut too.
void use_wal(Db& db) {
  for (int attempt = 0;; ++attempt) {
    try {
      if (db.text("PRAGMA journal_mode = WAL") != "wal") db.fail("cannot switch to WAL mode");
      db.exec("PRAGMA synchronous = FULL");
      return;
    } catch (const BusyError&) {
      if (attempt >= kBusyRetries) throw;
      std::this_thread::sleep_for(std::chrono::milliseconds(50 * (attempt + 1)));
    }
  }
}

std::string select_attempts(int version, bool with_curve) {
  return std::string(
             "SELECT id, trainee, task, task_title, task_sha256, started, duration_s, input, seed, score, passed, "
             "outcome, breakdown, ledger, engine, ") +
         (version >= 2 ? "course" : "''") + ", " + (with_curve ? "curve" : "'{}'") + ", " +
         (version >= 3 ? "signature" : "'invalid'") + " FROM attempts";
}

nlohmann::json parse_stored(const std::string& text, const fs::path& path, const std::string& id) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {  // not JSON, or a number past a double's (1e999: out_of_range)
    throw InputError(at(quote(path.string(), 200), "attempt " + id + " holds a field that is not JSON (corrupt)"));
  }
}

// Whether `task` (a file name as recorded) is what the filter's name means.
bool task_matches(const std::string& recorded, const std::string& wanted) {
  if (wanted.empty() || recorded == wanted) return true;
  const fs::path p(recorded);
  return p.filename().string() == wanted || p.stem().string() == wanted;
}

}  // namespace

RecordsStore::RecordsStore(fs::path path, std::unique_ptr<Db> db, int version)
    : path_(std::move(path)), db_(std::move(db)), version_(version) {}
RecordsStore::RecordsStore(RecordsStore&&) noexcept = default;
RecordsStore& RecordsStore::operator=(RecordsStore&&) noexcept = default;
RecordsStore::~RecordsStore() = default;

RecordsStore RecordsStore::open_for_writing(const fs::path& path) {
  const std::string odd = not_regular_reason(path);
  if (!odd.empty()) refuse(path, "is " + odd + ", not a records database");
  std::error_code ec;
  const bool exists = fs::exists(path, ec);
  if (exists && fs::file_size(path, ec) > 0) {
    if (!has_sqlite_header(path)) refuse(path, "is not a Pourlab records database (not an SQLite file)");
    if (!writable(path)) refuse(path, "is read-only (recording needs to write it and its folder)");
    auto db = std::make_unique<Db>(path.string(), SQLITE_OPEN_READWRITE);
    set_busy_timeout(*db);
    check_existing(*db, path);
    use_wal(*db);
    const int version = migrate(*db);
    return RecordsStore(path, std::move(db), version);
  }
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  if (ec) throw InputError(at(quote(path.string(), 200), "cannot create its folder: " + ec.message()));
  auto db = std::make_unique<Db>(path.string(), SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  set_busy_timeout(*db);
  use_wal(*db);
  const int version = migrate(*db);
  return RecordsStore(path, std::move(db), version);
}

RecordsStore RecordsStore::open_for_reading(const fs::path& path) {
  const std::string odd = not_regular_reason(path);
  if (!odd.empty()) refuse(path, "is " + odd + ", not a records database");
  std::error_code ec;
  if (!fs::exists(path, ec)) return RecordsStore(path, nullptr, 0);
  if (fs::file_size(path, ec) == 0) return RecordsStore(path, nullptr, 0);
  if (!has_sqlite_header(path)) refuse(path, "is not a Pourlab records database (not an SQLite file)");
  // SQLite reads a WAL database through its -shm file, which needs the folder writable.
  if (!writable(path)) refuse(path, "is read-only (copy it somewhere writable to read it)");
  auto db = std::make_unique<Db>(path.string(), SQLITE_OPEN_READWRITE);
  set_busy_timeout(*db);
  const int version = check_existing(*db, path);
  return RecordsStore(path, std::move(db), version);
}

bool RecordsStore::add(const Attempt& a) { return add_all({a}) == 1; }

std::size_t RecordsStore::add_all(const std::vector<Attempt>& attempts) {
  if (!db_) throw std::logic_error("records: add on a store opened for reading");
  std::size_t added = 0;
  in_transaction(*db_, [&] {
    added = 0;  // a retried transaction starts over
    Stmt exists(*db_, "SELECT 1 FROM attempts WHERE id = ?1");
    Stmt ins(*db_,
             "INSERT INTO attempts (id, trainee, task, task_title, task_sha256, started, duration_s, input, seed, "
             "score, passed, outcome, breakdown, ledger, curve, engine, course, signature) "
             "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18)");
    Stmt rep(*db_, "INSERT INTO replays (attempt, bytes) VALUES (?1, ?2)");
    for (const Attempt& a : attempts) {
      exists.bind(1, a.id);
      const bool there = exists.step();
      exists.reset();
      if (there) continue;
      ins.bind(1, a.id).bind(2, a.trainee).bind(3, a.task).bind(4, a.task_title).bind(5, a.task_sha256);
      ins.bind(6, a.started).bind(7, a.duration_s).bind(8, a.input);
      ins.bind(9, static_cast<std::int64_t>(a.seed));  // the bits of the unsigned seed, read back as such
      ins.bind(10, a.score).bind(11, std::int64_t{a.passed ? 1 : 0}).bind(12, a.outcome);
      ins.bind(13, a.breakdown.dump()).bind(14, a.ledger.dump()).bind(15, a.curve.dump());
      ins.bind(16, a.engine).bind(17, a.course).bind(18, a.signature);
      ins.run();
      rep.bind(1, a.id).bind_blob(2, a.replay);
      rep.run();
      ++added;
    }
  });
  return added;
}

std::vector<Attempt> RecordsStore::attempts(const AttemptFilter& f) const {
  std::vector<Attempt> out;
  if (!db_) return out;
  std::string sql = select_attempts(version_, f.with_curve) + " WHERE 1";
  if (!f.trainee.empty()) sql += " AND trainee = ?1";
  if (!f.course.empty()) sql += version_ >= 2 ? " AND course = ?2" : " AND 0";
  sql += " ORDER BY started, id";
  Stmt s(*db_, sql);
  if (!f.trainee.empty()) s.bind(1, f.trainee);
  if (!f.course.empty() && version_ >= 2) s.bind(2, f.course);
  while (s.step()) {
    Attempt a;
    a.task = s.column_text(2);
    if (!task_matches(a.task, f.task)) continue;
    a.id = s.column_text(0);
    a.trainee = s.column_text(1);
    a.task_title = s.column_text(3);
    a.task_sha256 = s.column_text(4);
    a.started = s.column_text(5);
    a.duration_s = s.column_double(6);
    a.input = s.column_text(7);
    a.seed = static_cast<std::uint64_t>(s.column_int(8));
    a.score = s.column_double(9);
    a.passed = s.column_int(10) != 0;
    a.outcome = s.column_text(11);
    a.breakdown = parse_stored(s.column_text(12), path_, a.id);
    a.ledger = parse_stored(s.column_text(13), path_, a.id);
    a.engine = s.column_text(14);
    a.course = s.column_text(15);
    if (f.with_curve) a.curve = parse_stored(s.column_text(16), path_, a.id);
    a.signature = s.column_text(17);
    out.push_back(std::move(a));
  }
  return out;
}

std::string RecordsStore::replay_bytes(const std::string& id) const {
  if (db_) {
    Stmt s(*db_, "SELECT bytes FROM replays WHERE attempt = ?1");
    s.bind(1, id);
    if (s.step()) return s.column_text(0);
  }
  throw InputError(at(quote(path_.string(), 200), "no replay of attempt " + quote(id)));
}

nlohmann::json RecordsStore::curve(const std::string& id) const {
  if (db_) {
    Stmt s(*db_, "SELECT curve FROM attempts WHERE id = ?1");
    s.bind(1, id);
    if (s.step()) return parse_stored(s.column_text(0), path_, id);
  }
  return nlohmann::json::object();
}

void RecordsStore::each_curve(const std::string& trainee,
                              const std::function<void(const std::string&, const std::string&)>& fn) const {
  if (!db_) return;
  Stmt s(*db_, "SELECT id, curve FROM attempts WHERE trainee = ?1 ORDER BY started, id");
  s.bind(1, trainee);
  while (s.step()) fn(s.column_text(0), s.column_text(1));
}

std::vector<std::string> RecordsStore::trainees() const {
  std::vector<std::string> out;
  if (!db_) return out;
  Stmt s(*db_, "SELECT DISTINCT trainee FROM attempts ORDER BY trainee");
  while (s.step()) out.push_back(s.column_text(0));
  return out;
}

void RecordsStore::update_result(const std::string& id, double score, bool passed, const nlohmann::json& breakdown,
                                 const nlohmann::json& ledger) {
  in_transaction(*db_, [&] {
    Stmt s(*db_, "UPDATE attempts SET score = ?2, passed = ?3, breakdown = ?4, ledger = ?5 WHERE id = ?1");
    s.bind(1, id).bind(2, score).bind(3, std::int64_t{passed ? 1 : 0}).bind(4, breakdown.dump()).bind(5, ledger.dump());
    s.run();
  });
}

fs::path default_records_path() {
  if (const char* p = std::getenv("POURLAB_RECORDS"); p != nullptr && *p != '\0') return p;
  if (const char* x = std::getenv("XDG_DATA_HOME"); x != nullptr && *x == '/') return fs::path(x) / "pourlab" / "records.sqlite";
  const char* home = std::getenv("HOME");
  if (home == nullptr || *home == '\0')
    throw InputError("records: neither POURLAB_RECORDS, XDG_DATA_HOME nor HOME is set; give --records FILE");
  return fs::path(home) / ".local" / "share" / "pourlab" / "records.sqlite";
}

}  // namespace pourlab::records
