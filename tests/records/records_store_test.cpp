// The records store (game/records/records_store.hpp): round trip of every field, idempotent
// adds, the schema migration from a version-1 database kept in tests/records/, and the
// refusals (not a records file, another program's SQLite, corrupt, read-only, newer) that
// must name the file and leave it byte for byte as it was.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <fstream>
#include <thread>

#include "core/errors.hpp"
#include "records/records_schema.hpp"
#include "records/report_site.hpp"
#include "records/records_store.hpp"
#include "records_test_support.hpp"

namespace pourlab::records {
namespace {

namespace fs = std::filesystem;
using testing::file_bytes;
using testing::fresh_dir;
using testing::sample_attempt;
using testing::sql;

AttemptFilter only(std::string trainee, std::string task = "", std::string course = "", bool curve = false) {
  AttemptFilter f;
  f.trainee = std::move(trainee);
  f.task = std::move(task);
  f.course = std::move(course);
  f.with_curve = curve;
  return f;
}

TEST(RecordsStore, KeepsEveryFieldOfAnAttempt) {
  const auto file = fresh_dir("roundtrip") / "sub" / "records.sqlite";
  auto store = RecordsStore::open_for_writing(file);
  EXPECT_EQ(store.schema_version(), schema_version());
  Attempt a = sample_attempt("Zoë \"O'Brien\" <script>alert(1)</script> 日本語");
  a.course = "basics";
  EXPECT_TRUE(store.add(a));
  EXPECT_FALSE(store.add(a)) << "the same id twice is one attempt";

  const auto back = RecordsStore::open_for_reading(file).attempts(only("", "", "", true));
  ASSERT_EQ(back.size(), 1u);
  const Attempt& b = back[0];
  EXPECT_EQ(b.id, a.id);
  EXPECT_EQ(b.trainee, a.trainee);
  EXPECT_EQ(b.task, a.task);
  EXPECT_EQ(b.task_title, a.task_title);
  EXPECT_EQ(b.task_sha256, a.task_sha256);
  EXPECT_EQ(b.started, a.started);
  EXPECT_EQ(b.duration_s, a.duration_s);
  EXPECT_EQ(b.input, a.input);
  EXPECT_EQ(b.seed, a.seed);
  EXPECT_EQ(b.score, a.score);
  EXPECT_EQ(b.passed, a.passed);
  EXPECT_EQ(b.outcome, a.outcome);
  EXPECT_EQ(b.breakdown, a.breakdown);
  EXPECT_EQ(b.ledger, a.ledger);
  EXPECT_EQ(b.curve, a.curve);
  EXPECT_EQ(b.engine, a.engine);
  EXPECT_EQ(b.course, "basics");
  EXPECT_EQ(store.replay_bytes(a.id), a.replay) << "replay bytes kept whole, zero byte included";
  EXPECT_THROW(store.replay_bytes("no-such-id"), InputError);

  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA journal_mode", -1, &st, nullptr);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(st, 0)), "wal");
  sqlite3_finalize(st);
  sqlite3_close(db);
}

TEST(RecordsStore, FiltersByTraineeTaskAndCourse) {
  const auto file = fresh_dir("filter") / "records.sqlite";
  auto store = RecordsStore::open_for_writing(file);
  store.add(sample_attempt("ana"));
  store.add(sample_attempt("ana", "scripts/tasks/pour.lua"));
  auto c = sample_attempt("ben");
  c.course = "basics";
  store.add(c);
  EXPECT_EQ(store.attempts().size(), 3u);
  EXPECT_EQ(store.attempts(only("ana")).size(), 2u);
  EXPECT_EQ(store.attempts(only("", "pour")).size(), 1u);
  EXPECT_EQ(store.attempts(only("", "catch.lua")).size(), 2u);
  EXPECT_EQ(store.attempts(only("", "scripts/tasks/catch.lua")).size(), 2u);
  EXPECT_EQ(store.attempts(only("ana", "catch")).size(), 1u);
  EXPECT_EQ(store.attempts(only("", "", "basics")).size(), 1u);
  EXPECT_EQ(store.trainees(), (std::vector<std::string>{"ana", "ben"}));
}

TEST(RecordsStore, MissingFileReadsAsNoAttemptsAndIsNotCreated) {
  const auto file = fresh_dir("missing") / "records.sqlite";
  EXPECT_TRUE(RecordsStore::open_for_reading(file).attempts().empty());
  EXPECT_FALSE(fs::exists(file));
}

TEST(RecordsStore, MigratesAVersionOneDatabase) {
  const auto file = fresh_dir("migrate") / "records.sqlite";
  fs::copy_file(fs::path(POURLAB_RECORDS_TESTS) / "v1_records.sqlite", file);
  const std::string before = file_bytes(file);
  {
    auto reader = RecordsStore::open_for_reading(file);
    EXPECT_EQ(reader.schema_version(), 1);
    const auto old = reader.attempts(only("", "", "x"));
    EXPECT_TRUE(old.empty()) << "a version-1 file has no courses";
    const auto all = reader.attempts();
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all[0].trainee, "Ana Müller");
    EXPECT_EQ(all[0].course, "");
  }
  EXPECT_EQ(file_bytes(file), before) << "reading does not migrate";

  auto store = RecordsStore::open_for_writing(file);
  EXPECT_EQ(store.schema_version(), schema_version());
  const auto all = store.attempts();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[1].trainee, "<script>alert(1)</script>");
  EXPECT_EQ(all[1].score, 40);
  EXPECT_FALSE(all[1].passed);
  EXPECT_EQ(all[1].outcome, "abandoned");
  EXPECT_EQ(store.replay_bytes(all[0].id), "replay one");
  EXPECT_EQ(all[0].signature, kSignatureInvalid) << "unsigned before migration 3";
  auto a = sample_attempt("Ana Müller");
  a.course = "basics";
  EXPECT_TRUE(store.add(a));
  EXPECT_EQ(store.attempts(only("", "", "basics")).size(), 1u);
  EXPECT_EQ(RecordsStore::open_for_writing(file).schema_version(), schema_version()) << "a second open is a no-op";
}

// The attempt signing migration (3) from a database the schema-2 build wrote
// (v2_records.sqlite, make_v2_fixture.sh): its attempts keep every field, and what their
// unsigned replays say is "invalid" (no signature); an attempt added after it keeps its own.
TEST(RecordsStore, MigratesAVersionTwoDatabase) {
  const auto file = fresh_dir("migrate2") / "records.sqlite";
  fs::copy_file(fs::path(POURLAB_RECORDS_TESTS) / "v2_records.sqlite", file);
  const std::string before = file_bytes(file);
  std::vector<Attempt> old;
  {
    auto reader = RecordsStore::open_for_reading(file);
    EXPECT_EQ(reader.schema_version(), 2);
    old = reader.attempts(only("", "", "", true));
    ASSERT_EQ(old.size(), 2u);
    EXPECT_EQ(old[0].trainee, "Ana Müller");
    EXPECT_EQ(old[0].outcome, "timed_out");
    EXPECT_EQ(old[1].outcome, "abandoned");
    for (const auto& a : old) EXPECT_EQ(a.signature, kSignatureInvalid) << "read as it is, unmigrated";
  }
  EXPECT_EQ(file_bytes(file), before) << "reading does not migrate";

  auto store = RecordsStore::open_for_writing(file);
  EXPECT_EQ(store.schema_version(), 3);
  const auto all = store.attempts(only("", "", "", true));
  ASSERT_EQ(all.size(), 2u);
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(all[i].id, old[i].id);
    EXPECT_EQ(all[i].score, old[i].score);
    EXPECT_EQ(all[i].breakdown, old[i].breakdown);
    EXPECT_EQ(all[i].curve, old[i].curve);
    EXPECT_EQ(all[i].signature, kSignatureInvalid);
    EXPECT_EQ(attempt_summary_json(all[i])["signed"], false);
    EXPECT_FALSE(store.replay_bytes(all[i].id).empty());
  }
  auto a = sample_attempt("Ben");
  a.signature = kSignatureUnknownKey;
  EXPECT_TRUE(store.add(a));
  const auto ben = store.attempts(only("Ben"));
  ASSERT_EQ(ben.size(), 1u);
  EXPECT_EQ(ben[0].signature, kSignatureUnknownKey);
  EXPECT_EQ(attempt_summary_json(ben[0])["signed"], "unknown key");
}

// Each refusal: an InputError naming the file, and the file unchanged, with no -wal beside it.
void expect_refused(const fs::path& file, const std::string& why) {
  const std::string before = file_bytes(file);
  for (int reading = 0; reading < 2; ++reading) {
    try {
      if (reading)
        RecordsStore::open_for_reading(file);
      else
        RecordsStore::open_for_writing(file);
      ADD_FAILURE() << file << " was accepted (" << why << ")";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
      EXPECT_NE(msg.find(why), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
    EXPECT_EQ(file_bytes(file), before) << why;
    EXPECT_FALSE(fs::exists(file.string() + "-wal")) << why;
  }
}

TEST(RecordsStore, RefusesATextFile) {
  const auto file = fresh_dir("text") / "notes.sqlite";
  std::ofstream(file) << "this is not a database\n";
  expect_refused(file, "not a Pourlab records database");
}

TEST(RecordsStore, RefusesAnotherProgramsDatabase) {
  const auto file = fresh_dir("other") / "other.sqlite";
  sql(file, "CREATE TABLE things (x); INSERT INTO things VALUES (1);");
  expect_refused(file, "another program");
}

TEST(RecordsStore, RefusesANewerVersion) {
  const auto file = fresh_dir("newer") / "records.sqlite";
  fs::copy_file(fs::path(POURLAB_RECORDS_TESTS) / "v1_records.sqlite", file);
  sql(file, "PRAGMA user_version = 99;");
  expect_refused(file, "newer Pourlab");
}

TEST(RecordsStore, RefusesACorruptFile) {
  const auto file = fresh_dir("corrupt") / "records.sqlite";
  fs::copy_file(fs::path(POURLAB_RECORDS_TESTS) / "v1_records.sqlite", file);
  std::string bytes = file_bytes(file);
  ASSERT_GT(bytes.size(), 8192u);
  for (std::size_t i = 4096; i < 8192; ++i) bytes[i] = static_cast<char>(0xA5 ^ (i * 31));  // page 2 garbled
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  expect_refused(file, "corrupt");
}

// A stored field with 1e999 is valid JSON that nlohmann refuses with out_of_range, not
// parse_error: pourlab records said "internal error", exit 1. The file is left as it was.
TEST(RecordsStore, AFieldWithANumberPastADoubleIsCorrupt) {
  const auto file = fresh_dir("huge-number") / "records.sqlite";
  fs::copy_file(fs::path(POURLAB_RECORDS_TESTS) / "v2_records.sqlite", file);
  sql(file, "UPDATE attempts SET breakdown = '[{\"value\": 1e999}]' WHERE rowid = 1;");
  const std::string before = file_bytes(file);
  try {
    RecordsStore::open_for_reading(file).attempts();
    ADD_FAILURE() << "a field with 1e999 was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds a field that is not JSON (corrupt)"), std::string::npos) << e.what();
  }
  EXPECT_EQ(file_bytes(file), before);
}

TEST(RecordsStore, RefusesAReadOnlyFile) {
  const auto file = fresh_dir("readonly") / "records.sqlite";
  fs::copy_file(fs::path(POURLAB_RECORDS_TESTS) / "v1_records.sqlite", file);
  fs::permissions(file, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  expect_refused(file, "read-only");
}

TEST(RecordsStore, RefusesADirectory) {
  const auto dir = fresh_dir("dir");
  try {
    RecordsStore::open_for_writing(dir);
    ADD_FAILURE() << "a directory was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("directory"), std::string::npos) << e.what();
  }
}

// Writers on separate connections at once (as two stations' processes on a shared folder):
// every attempt lands, none is lost to "database is locked".
TEST(RecordsStore, ConcurrentWritersAllLand) {
  const auto file = fresh_dir("concurrent") / "records.sqlite";
  constexpr int kWriters = 4, kEach = 25;
  std::vector<std::thread> writers;
  for (int w = 0; w < kWriters; ++w)
    writers.emplace_back([&, w] {
      auto store = RecordsStore::open_for_writing(file);
      for (int i = 0; i < kEach; ++i) store.add(sample_attempt("writer " + std::to_string(w)));
    });
  for (auto& t : writers) t.join();
  EXPECT_EQ(RecordsStore::open_for_reading(file).attempts().size(), static_cast<std::size_t>(kWriters * kEach));
}

}  // namespace
}  // namespace pourlab::records

namespace pourlab::records {
namespace {

// The progress plot's line is a course's pass mark where the exercise is in a course; an
// exercise in none gets no invented mark, only how many attempts passed.
TEST(Report, DrawsACoursesPassMarkAndOtherwiseCountsPassedAttempts) {
  const auto dir = fresh_dir("report-marks");
  const auto file = dir / "records.sqlite";
  {
    auto store = RecordsStore::open_for_writing(file);
    auto skim = sample_attempt("Ana", "scripts/tasks/skim.lua", 80);
    skim.passed = true;
    auto skim2 = sample_attempt("Ana", "scripts/tasks/skim.lua", 30);
    skim2.passed = false;
    store.add_all({sample_attempt("Ana", "scripts/tasks/catch.lua", 65), skim, skim2});
  }
  Course c;
  c.title = "Pouring basics";
  c.steps.push_back({"scripts/tasks/catch.lua", "catch", 70, 1});
  ReportOptions o;
  o.out = dir / "site";
  o.courses = {c};
  const auto sum = write_report(RecordsStore::open_for_reading(file), o);
  EXPECT_EQ(sum.attempts, 3u);
  std::string page;
  for (const auto& e : fs::directory_iterator(o.out))
    if (e.path().filename().string().rfind("trainee-", 0) == 0) page = file_bytes(e.path());
  ASSERT_FALSE(page.empty());
  EXPECT_NE(page.find("pass mark 70 (Pouring basics)"), std::string::npos);
  EXPECT_NE(page.find("passed attempts: 1 of 2"), std::string::npos);
  EXPECT_EQ(page.find("passed from"), std::string::npos) << "no mark made up from the scores";
  EXPECT_EQ(std::count_if(fs::directory_iterator(o.out), fs::directory_iterator(),
                          [](const fs::directory_entry& e) { return e.path().extension() == ".tmp"; }),
            0) << "no temporary page left";
}

}  // namespace
}  // namespace pourlab::records
