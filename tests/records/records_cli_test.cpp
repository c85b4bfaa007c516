// The records from the command line: `pourlab play --trainee` records the attempt (finished,
// timed out or abandoned), `pourlab records [--json]` lists it with a replay file that
// `pourlab replay` reproduces, `records merge` is idempotent and keeps replays, `records
// rescore` shows what a revised task moves, bad names and bad files exit 2 in one line, two
// plays at once both land, and a SIGKILL mid-attempt loses nothing recorded before it.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "core/digest.hpp"
#include "records/display_width.hpp"
#include "records/records_store.hpp"
#include "run_command.hpp"
#include "records_test_support.hpp"

namespace pourlab::testing {
namespace {

namespace fs = std::filesystem;

const std::string kCatch = std::string(POURLAB_SOURCE_ROOT) + "/scripts/tasks/catch.lua";

nlohmann::json records_json(const fs::path& db, std::vector<std::string> more = {}) {
  std::vector<std::string> args = {"records", "--records", db.string(), "--json"};
  args.insert(args.end(), more.begin(), more.end());
  const auto r = run_pourlab(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

std::string integrity(const fs::path& db) {
  sqlite3* h = nullptr;
  if (sqlite3_open(db.c_str(), &h) != SQLITE_OK) return "cannot open";
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(h, "PRAGMA integrity_check", -1, &st, nullptr);
  std::string verdict = sqlite3_step(st) == SQLITE_ROW ? reinterpret_cast<const char*>(sqlite3_column_text(st, 0)) : "";
  sqlite3_finalize(st);
  sqlite3_close(h);
  return verdict;
}

pid_t spawn_pourlab(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<std::string> copy = args;
    std::vector<char*> argv;
    std::string bin = POURLAB_BIN;
    argv.push_back(bin.data());
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (!freopen("/dev/null", "w", stdout) || !freopen("/dev/null", "w", stderr)) _exit(127);
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

TEST(RecordsCli, PlayRecordsAnAttemptThatListsAndReplays) {
  const auto db = fresh_dir("cli-play") / "records.sqlite";
  const std::string name = "Zoë \"O'Brien\" <script>alert(1)</script>";
  const auto play = run_pourlab({"play", kCatch, "--trainee", name, "--records", db.string(), "--json"});
  ASSERT_TRUE(play.exit_code == 0 || play.exit_code == 1) << play.err;
  EXPECT_NE(play.err.find("recorded attempt"), std::string::npos) << play.err;
  const auto result = nlohmann::json::parse(play.out);

  const auto list = records_json(db);
  ASSERT_EQ(list["attempts"].size(), 1u);
  const auto& a = list["attempts"][0];
  for (const char* key : {"id", "trainee", "task", "task_title", "task_sha256", "started", "duration_s", "input",
                          "seed", "score", "passed", "breakdown", "ledger", "replay"})
    EXPECT_TRUE(a.contains(key)) << key;
  EXPECT_EQ(a["trainee"], name);
  EXPECT_EQ(a["task_title"], "Catch the stream");
  std::ifstream in(kCatch, std::ios::binary);
  const std::string task_bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(a["task_sha256"], sha256_hex(task_bytes));
  EXPECT_TRUE(std::regex_match(a["id"].get<std::string>(),
                               std::regex("[0-9a-f]{8}-[0-9a-f]{4}-4[0-9a-f]{3}-[89ab][0-9a-f]{3}-[0-9a-f]{12}")));
  EXPECT_TRUE(std::regex_match(a["started"].get<std::string>(),
                               std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z)")));
  EXPECT_EQ(a["score"], result["score"]);
  EXPECT_EQ(a["passed"], result["passed"]);
  EXPECT_EQ(a["breakdown"], result["breakdown"]);
  EXPECT_EQ(a["ledger"], result["ledger"]);
  EXPECT_EQ(a["input"], "demo");
  EXPECT_EQ(a["outcome"], "timed_out");
  EXPECT_NEAR(a["duration_s"].get<double>(), 14.0, 0.01);

  const std::string replay = a["replay"];
  ASSERT_TRUE(fs::is_regular_file(replay)) << replay;
  const auto again = run_pourlab({"replay", replay, "--json"});
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(again.out)["score"], a["score"]) << "the stored replay reproduces the score";

  const auto table = run_pourlab({"records", "--records", db.string()});
  EXPECT_EQ(table.exit_code, 0);
  EXPECT_NE(table.out.find("<script>"), std::string::npos) << "the table shows the name as typed";
  EXPECT_NE(table.out.find("1 attempts"), std::string::npos) << table.out;
}

TEST(RecordsCli, AnAttemptStoppedEarlyIsKeptAsAbandoned) {
  const auto db = fresh_dir("cli-abandoned") / "records.sqlite";
  const auto play = run_pourlab({"play", kCatch, "--trainee", "ana", "--records", db.string(), "--frames", "60"});
  ASSERT_TRUE(play.exit_code == 0 || play.exit_code == 1) << play.err;
  const auto list = records_json(db, {"--trainee", "ana"});
  ASSERT_EQ(list["attempts"].size(), 1u);
  EXPECT_EQ(list["attempts"][0]["outcome"], "abandoned");
  EXPECT_NEAR(list["attempts"][0]["duration_s"].get<double>(), 1.0, 0.01);
  EXPECT_TRUE(records_json(db, {"--trainee", "ben"})["attempts"].empty());
}

TEST(RecordsCli, TheDefaultFileFollowsTheEnvironment) {
  const auto dir = fresh_dir("cli-default");
  ::setenv("XDG_DATA_HOME", dir.c_str(), 1);
  ::unsetenv("POURLAB_RECORDS");
  const auto play = run_pourlab({"play", kCatch, "--trainee", "ana", "--frames", "10"});
  EXPECT_TRUE(fs::exists(dir / "pourlab" / "records.sqlite")) << play.err;
  ::setenv("POURLAB_RECORDS", (dir / "other.sqlite").c_str(), 1);
  run_pourlab({"play", kCatch, "--trainee", "ana", "--frames", "10"});
  EXPECT_TRUE(fs::exists(dir / "other.sqlite"));
  ::unsetenv("POURLAB_RECORDS");
  ::unsetenv("XDG_DATA_HOME");
}

TEST(RecordsCli, BadNamesAndBadFilesExitTwoInOneLine) {
  const auto dir = fresh_dir("cli-bad");
  const auto db = dir / "records.sqlite";
  const auto long_name = run_pourlab({"play", kCatch, "--trainee", std::string(10000, 'x'), "--records", db.string()});
  EXPECT_EQ(long_name.exit_code, 2);
  EXPECT_NE(long_name.err.find("at most 200"), std::string::npos) << long_name.err;
  EXPECT_LT(long_name.err.size(), 400u) << "the message cuts the name";
  EXPECT_FALSE(fs::exists(db)) << "nothing is created for a refused name";

  const auto text = dir / "notes.txt";
  std::ofstream(text) << "shopping list\n";
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"play", kCatch, "--trainee", "ana", "--records", text.string()},
           {"records", "--records", text.string()},
           {"records", "--records", text.string(), "merge", text.string()}}) {
    const auto r = run_pourlab(args);
    EXPECT_EQ(r.exit_code, 2) << args[0];
    EXPECT_NE(r.err.find(text.string()), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_EQ(file_bytes(text), "shopping list\n");
}

// A records file edited by hand: a pour curve holding a number past a double's (1e999) is
// named as corrupt, exit 2, and the file is left as it was (it was an internal error, exit 1).
TEST(RecordsCli, AReportOfACurveWithANumberPastADoubleIsExitTwo) {
  const auto dir = fresh_dir("report-huge");
  const auto db = dir / "records.sqlite";
  fs::copy_file(fs::path(POURLAB_RECORDS_TESTS) / "v2_records.sqlite", db);
  sql(db, "UPDATE attempts SET curve = '{\"t\": [0, 1e999]}';");
  const std::string before = file_bytes(db);
  const auto r = run_pourlab({"report", "--records", db.string(), "--out", (dir / "site").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("holds a pour curve that is not JSON (corrupt)"), std::string::npos) << r.err;
  EXPECT_EQ(file_bytes(db), before);
}

TEST(RecordsCli, MergeIsIdempotentAndKeepsReplays) {
  const auto here = fresh_dir("cli-merge-here") / "records.sqlite";
  const auto there_dir = fresh_dir("cli-merge-there");
  const auto there = there_dir / "records.sqlite";
  ASSERT_NE(run_pourlab({"play", kCatch, "--trainee", "ana", "--records", here.string(), "--frames", "120"}).exit_code, 2);
  ASSERT_NE(run_pourlab({"play", kCatch, "--trainee", "ben", "--records", there.string(), "--frames", "240"}).exit_code, 2);

  const auto first = run_pourlab({"records", "--records", here.string(), "merge", there.string(), "--json"});
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(nlohmann::json::parse(first.out)["added"], 1);
  const auto second = run_pourlab({"records", "--records", here.string(), "merge", there.string()});
  EXPECT_EQ(second.exit_code, 0);
  EXPECT_NE(second.out.find("0 attempts added, 1 already there"), std::string::npos) << second.out;

  fs::remove_all(there_dir);  // the other station's files are gone
  const auto list = records_json(here, {"--trainee", "ben"});
  ASSERT_EQ(list["attempts"].size(), 1u);
  const auto replay = run_pourlab({"replay", list["attempts"][0]["replay"].get<std::string>()});
  EXPECT_EQ(replay.exit_code, 0) << replay.err;
  EXPECT_EQ(records_json(here)["attempts"].size(), 2u);
}

TEST(RecordsCli, RescoreShowsWhatARevisedTaskMovesAndChangesNothingUnlessAsked) {
  const auto dir = fresh_dir("cli-rescore");
  const auto db = dir / "records.sqlite";
  ASSERT_NE(run_pourlab({"play", kCatch, "--trainee", "ana", "--records", db.string()}).exit_code, 2);
  const auto same = run_pourlab({"records", "--records", db.string(), "rescore", "--json"});
  ASSERT_EQ(same.exit_code, 0) << same.err;
  EXPECT_EQ(nlohmann::json::parse(same.out)["moved"], 0) << same.out;

  std::string source = file_bytes(kCatch);
  const auto at = source.find("local TARGET = 150");
  ASSERT_NE(at, std::string::npos);
  source.replace(at, 18, "local TARGET = 400");
  const auto revised = dir / "catch.lua";
  std::ofstream(revised) << source;
  const double before = records_json(db)["attempts"][0]["score"];
  const auto look = run_pourlab({"records", "--records", db.string(), "rescore", "--task", revised.string()});
  ASSERT_EQ(look.exit_code, 0) << look.err;
  EXPECT_NE(look.out.find("1 moved"), std::string::npos) << look.out;
  EXPECT_EQ(records_json(db)["attempts"][0]["score"].get<double>(), before) << "a look changes nothing";
  const auto apply = run_pourlab({"records", "--records", db.string(), "rescore", "--task", revised.string(), "--apply"});
  ASSERT_EQ(apply.exit_code, 0) << apply.err;
  EXPECT_LT(records_json(db)["attempts"][0]["score"].get<double>(), before) << "--apply writes the new score";
}

TEST(RecordsCli, TwoPlaysAtOnceBothLand) {
  const auto db = fresh_dir("cli-two") / "records.sqlite";
  std::vector<pid_t> pids;
  for (const char* who : {"ana", "ben", "cleo"})
    pids.push_back(spawn_pourlab({"play", kCatch, "--trainee", who, "--records", db.string(), "--frames", "120"}));
  for (pid_t p : pids) {
    int status = 0;
    waitpid(p, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) <= 1);
  }
  EXPECT_EQ(records_json(db)["attempts"].size(), 3u);
}

// SIGKILL at points through attempts (during play and, for the later delays, while the
// attempt is being written): every attempt recorded before stays, and the file checks ok.
TEST(RecordsCli, SigkillLosesNothingRecordedBefore) {
  const auto db = fresh_dir("cli-kill") / "records.sqlite";
  ASSERT_NE(run_pourlab({"play", kCatch, "--trainee", "ana", "--records", db.string(), "--frames", "60"}).exit_code, 2);
  std::size_t recorded = 1;
  int killed = 0;
  // A whole share_stock attempt (30 s simulated) takes some 0.6 s here: the delays fall in
  // play, in the write and after it.
  const std::string task = std::string(POURLAB_SOURCE_ROOT) + "/scripts/tasks/share_stock.lua";
  for (int delay_ms = 10; delay_ms <= 760; delay_ms += 50) {
    const pid_t p = spawn_pourlab({"play", task, "--trainee", "ben", "--records", db.string()});
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    ::kill(p, SIGKILL);
    int status = 0;
    waitpid(p, &status, 0);
    if (WIFEXITED(status)) ++recorded;  // it finished before the kill: its attempt counts too
    else ++killed;
    EXPECT_EQ(integrity(db), "ok") << "killed after " << delay_ms << " ms";
    const auto list = records_json(db);
    EXPECT_GE(list["attempts"].size(), recorded) << delay_ms;
    EXPECT_LE(list["attempts"].size(), recorded + 1) << "at most the attempt being written lands";
    recorded = list["attempts"].size();
    EXPECT_EQ(list["attempts"][0]["trainee"], "ana");
  }
  EXPECT_GT(killed, 3) << "the kills must hit running attempts to test anything";
}

}  // namespace
}  // namespace pourlab::testing

namespace pourlab::testing {
namespace {

// POURLAB_KEY_FILE set for one scope: a station with its own key.
struct KeyFile {
  explicit KeyFile(const fs::path& path) { setenv("POURLAB_KEY_FILE", path.c_str(), 1); }
  ~KeyFile() { unsetenv("POURLAB_KEY_FILE"); }
};

TEST(RecordsCli, AnAttemptsSignatureIsCheckedWhenRecordedAndAgainWhenMerged) {
  const auto dir = fresh_dir("cli-signed");
  const auto station1 = dir / "one.sqlite", station2 = dir / "two.sqlite", school = dir / "school.sqlite";
  {
    KeyFile key(dir / "key-one");
    ASSERT_NE(run_pourlab({"play", kCatch, "--trainee", "ana", "--records", station1.string(), "--frames", "120"}).exit_code, 2);
    const auto mine = records_json(station1);
    ASSERT_EQ(mine["attempts"].size(), 1u);
    EXPECT_EQ(mine["attempts"][0]["signed"], true) << "recorded here, with this station's key";
    // The replay file beside the records carries the signature: `pourlab replay` checks it too.
    const auto replay = run_pourlab({"replay", mine["attempts"][0]["replay"].get<std::string>(), "--json"});
    ASSERT_EQ(replay.exit_code, 0) << replay.err;
    EXPECT_EQ(nlohmann::json::parse(replay.out)["signed"], true);
    const auto table = run_pourlab({"records", "--records", station1.string()});
    EXPECT_NE(table.out.find(" signed "), std::string::npos) << table.out;
  }
  {
    KeyFile key(dir / "key-two");
    ASSERT_NE(run_pourlab({"play", kCatch, "--trainee", "ben", "--records", station2.string(), "--frames", "120"}).exit_code, 2);
  }
  // An edited replay at station 2 (a byte of its content changed, the signature left).
  sql(station2, "UPDATE replays SET bytes = CAST(replace(CAST(bytes AS TEXT), 'catch', 'cAtch') AS BLOB);");
  {
    KeyFile key(dir / "key-one");  // the school's computer holds station 1's key
    for (const auto& from : {station1, station2}) {
      const auto r = run_pourlab({"records", "--records", school.string(), "merge", from.string()});
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    const auto all = records_json(school);
    ASSERT_EQ(all["attempts"].size(), 2u);
    for (const auto& a : all["attempts"]) EXPECT_EQ(a["signed"], a["trainee"] == "ana" ? nlohmann::json(true) : nlohmann::json("unknown key")) << a["trainee"];
  }
  {
    KeyFile key(dir / "key-two");  // under station 2's key its edited replay is caught
    const auto again = dir / "again.sqlite";
    ASSERT_EQ(run_pourlab({"records", "--records", again.string(), "merge", station2.string()}).exit_code, 0);
    EXPECT_EQ(records_json(again)["attempts"][0]["signed"], false);
    ASSERT_EQ(run_pourlab({"records", "--records", again.string(), "merge", station1.string()}).exit_code, 0);
    EXPECT_EQ(records_json(again, {"--trainee", "ana"})["attempts"][0]["signed"], "unknown key");
  }
}

// A database of generated attempts and the course's standings from the command line.
TEST(RecordsCli, CourseStandingsAsATableAndAsJson) {
  const auto db = fresh_dir("cli-course") / "records.sqlite";
  {
    auto store = records::RecordsStore::open_for_writing(db);
    auto at = [](const std::string& who, const std::string& task, double score) {
      return sample_attempt(who, "scripts/tasks/" + task + ".lua", score);
    };
    store.add_all({at("李小龍", "catch", 90), at("李小龍", "pour_to_mark", 71), at("李小龍", "skim", 20),
                   at("Zoë", "catch", 65), at("Zoë", "catch", 69)});
  }
  const auto json = run_pourlab({"records", "--records", db.string(), "--course", "basics", "--json"});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["course"]["name"], "basics");
  ASSERT_EQ(j["course"]["steps"].size(), 5u);
  ASSERT_EQ(j["trainees"].size(), 2u);
  const auto& zoe = j["trainees"][0];  // sorted by name: "Z" < "李"
  EXPECT_EQ(zoe["trainee"], "Zoë");
  EXPECT_EQ(zoe["steps"][0]["attempts"], 2);
  EXPECT_EQ(zoe["steps"][0]["best"], 69);
  EXPECT_EQ(zoe["steps"][0]["passed"], false) << "69 is under the course's 70";
  EXPECT_EQ(zoe["next"], "catch");
  const auto& li = j["trainees"][1];
  EXPECT_EQ(li["steps"][1]["passed"], true);
  EXPECT_EQ(li["steps"][2]["unlocked"], true);
  EXPECT_EQ(li["steps"][3]["unlocked"], false);
  EXPECT_EQ(li["next"], "skim");

  const auto one = run_pourlab({"records", "--records", db.string(), "--course", "basics", "--trainee", "Zoë", "--json"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(nlohmann::json::parse(one.out)["trainees"].size(), 1u);

  // The table: each row's columns line up on the terminal, whatever the name's bytes.
  const auto table = run_pourlab({"records", "--records", db.string(), "--course", "basics"});
  ASSERT_EQ(table.exit_code, 0) << table.err;
  std::vector<std::string> rows;
  std::istringstream lines(table.out);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("Zoë", 0) == 0 || line.rfind("李小龍", 0) == 0) rows.push_back(line);
  ASSERT_EQ(rows.size(), 2u) << table.out;
  auto next_column = [](const std::string& row) { return records::display_width(row.substr(0, row.rfind("  ") + 2)); };
  EXPECT_EQ(next_column(rows[0]), next_column(rows[1])) << table.out;
  EXPECT_EQ(next_column(rows[0]), 24u + 5 * 20 + 2) << table.out;
  EXPECT_NE(rows[1].find("skim"), std::string::npos);

  // A broken course: its file and line, exit 2, from records and from check.
  const auto bad = write_temp_task("bad_course", "return course { title = 't', brief = 'b',\n"
                                                 "  exercise { task = 'catch', pass_mark = 101 } }\n");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"records", "--records", db.string(), "--course", bad},
        std::vector<std::string>{"check", "--course", bad}}) {
    const auto r = run_pourlab(args);
    EXPECT_EQ(r.exit_code, 2) << args[0];
    EXPECT_NE(r.err.find("bad_course.lua:2:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("pass_mark"), std::string::npos) << r.err;
  }
  const auto ok = run_pourlab({"check", std::string(POURLAB_SOURCE_ROOT) + "/scripts/courses/basics.lua"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("ok -- course \"Pouring basics\", 5 exercises"), std::string::npos) << ok.out;
  EXPECT_EQ(run_pourlab({"records", "--records", db.string(), "--course", "nosuch"}).exit_code, 2);
}

}  // namespace
}  // namespace pourlab::testing
