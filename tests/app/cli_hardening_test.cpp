// Issue 23, through the command line as the findings came: endless or blocking inputs (4),
// numbers read leniently (6), writers that replaced what they should not (7), messages that
// echoed raw input (8) and replays that said nothing about who wrote them (9, signing). Each
// bad case must end quickly with its exit code and one line on stderr.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

#include "run_command.hpp"

namespace pourlab {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::run_pourlab;

std::string task_path(const std::string& name) { return std::string(POURLAB_SOURCE_ROOT) + "/scripts/tasks/" + name + ".lua"; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void spit(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

bool one_line(const std::string& err) { return !err.empty() && err.find('\n') == err.size() - 1; }

// A folder of its own per test, and a signing key in it: the tests never touch the user's.
class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("pourlab_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ::setenv("POURLAB_KEY_FILE", (dir_ / "signing.key").c_str(), 1);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A short recorded session of catch (60 frames), recorded once per test that needs one.
  fs::path recording() {
    const fs::path p = dir_ / "short.replay";
    if (!fs::exists(p)) {
      const auto r = run_pourlab({"play", task_path("catch"), "--frames", "60", "--record", p.string()});
      EXPECT_LE(r.exit_code, 1) << r.err;
    }
    return p;
  }

  // Exit 2, one line naming what, within `seconds`.
  static void expect_refused(const CommandResult& r, const std::string& says, double seconds = 5, int code = 2) {
    EXPECT_EQ(r.exit_code, code) << r.err << r.out;
    EXPECT_TRUE(one_line(r.err)) << "[" << r.err << "]";
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
    EXPECT_LT(r.seconds, seconds) << r.err;
  }

  fs::path dir_;
};

// FNV-1a 64 as docs/replay-format.md ("Checksums") defines a block's check.
std::uint64_t fnv1a64(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

// The header of a replay text edited and its block's checksum made right again, as a
// careful forger would (the checksums catch damage, not intent).
std::string with_header(std::string text, const std::string& from, const std::string& to) {
  const auto l2 = text.find('\n') + 1;
  const auto l3 = text.find('\n', l2) + 1;
  std::string header = text.substr(l2, l3 - l2);
  const auto at = header.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  header.replace(at, from.size(), to);
  const auto l4 = text.find('\n', l3) + 1;
  std::string head = text.substr(0, l2) + header;
  char check[64];
  std::snprintf(check, sizeof check, "check 0 %016llx\n", static_cast<unsigned long long>(fnv1a64(head)));
  return head + check + text.substr(l4);
}

// ---- finding 4: endless or blocking inputs -------------------------------------------------

TEST_F(Cli, ADeviceAFifoOrAHugeFileAsAReplayIsRefusedAtOnce) {
  expect_refused(run_pourlab({"replay", "/dev/zero"}), "is a character device, not a regular file");
  const fs::path fifo = dir_ / "x.replay";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused(run_pourlab({"replay", fifo.string()}), "is a FIFO, not a regular file");
  expect_refused(run_pourlab({"play", task_path("catch"), "--input", "replay:" + fifo.string()}), "is a FIFO");
  // A sparse file past the cap: refused by its size, before a byte is read.
  const fs::path huge = dir_ / "huge.replay";
  { std::ofstream(huge) << ""; }
  fs::resize_file(huge, (256u << 20) + 1);
  expect_refused(run_pourlab({"replay", huge.string()}), "over the limit");
}

TEST_F(Cli, ADeviceOrAFifoAsTheExpectedResultIsRefused) {
  const fs::path rec = recording();
  expect_refused(run_pourlab({"replay", rec.string(), "--expected", "/dev/zero"}), "is a character device");
  const fs::path fifo = dir_ / "e.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused(run_pourlab({"replay", rec.string(), "--expected", fifo.string()}), "is a FIFO");
}

TEST_F(Cli, CalibrateGivesUpOnASilentPortAsTrackerDoes) {
  // It used to wait on /dev/null without end; now, like `pourlab tracker`, after 3 s.
  for (const std::string port : {"/dev/null", "/dev/pourlab-no-such-port"}) {
    const auto r = run_pourlab({"calibrate", port, "--out", (dir_ / "cal.json").string()});
    EXPECT_EQ(r.exit_code, 1) << port << ": " << r.err;
    EXPECT_NE(r.err.find("pourlab calibrate: "), std::string::npos) << r.err;
    EXPECT_LT(r.seconds, 8) << port;
    EXPECT_FALSE(fs::exists(dir_ / "cal.json"));
  }
  const auto t = run_pourlab({"tracker", "/dev/pourlab-no-such-port"});
  const auto c = run_pourlab({"calibrate", "/dev/pourlab-no-such-port"});
  // The same diagnosis, word for word after the command's name.
  const auto t_at = t.err.find("pourlab tracker: "), c_at = c.err.find("pourlab calibrate: ");
  ASSERT_NE(t_at, std::string::npos) << t.err;
  ASSERT_NE(c_at, std::string::npos) << c.err;
  EXPECT_EQ(t.err.substr(t_at + 17), c.err.substr(c_at + 19));
}

// ---- finding 6: numbers read strictly ------------------------------------------------------

TEST_F(Cli, NegativeEmptyAndNonFiniteNumbersAreRefused) {
  expect_refused(run_pourlab({"sim", "paper", "--steps", "-1"}), "--steps: '-1' is out of range");
  expect_refused(run_pourlab({"sim", "paper", "--seed", "-1"}), "--seed: '-1' is not a whole number");
  expect_refused(run_pourlab({"sim", "paper", "--steps", "12abc"}), "--steps: '12abc' is not a whole number");
  expect_refused(run_pourlab({"vessel", "box:w=2,h=2,d=2", "--theta", ""}), "--theta: '' is not a finite number");
  expect_refused(run_pourlab({"vessel", "box:w=2,h=2,d=2", "--volume", "nan"}), "--volume: 'nan'");
  expect_refused(run_pourlab({"check", task_path("catch"), "--seconds", "nan"}), "--seconds: 'nan' is not a finite");
  expect_refused(run_pourlab({"check", task_path("catch"), "--seconds", "601"}), "out of range [0, 600]");
  expect_refused(run_pourlab({"tracker", "/dev/null", "--count", "-2"}), "--count: '-2' is out of range");
  expect_refused(run_pourlab({"tracker", "/dev/null", "--silence", "inf"}), "--silence: 'inf'");
  expect_refused(run_pourlab({"sim", "paper", "--set", "gravity=nan"}), "--set gravity: 'nan' is not a finite");
  expect_refused(run_pourlab({"sim", "rain", "--set", "particles=1e3"}), "--set particles: '1e3' is not a whole");
  // The pour model's own message did not say it came from --set pour.
  expect_refused(run_pourlab({"sim", "carry", "--set", "pour=xx"}), "carry scene: --set pour: invalid pour model 'xx'");
  expect_refused(run_pourlab({"sim", "paper", "--set", "pour="}), "paper scene: --set pour: invalid pour model ''");
  const auto frames = run_pourlab({"play", task_path("catch"), "--frames", "-1"});
  expect_refused(frames, "--frames: '-1' is out of range");
  EXPECT_LT(frames.err.size(), 200u) << frames.err;  // it printed a 309-digit range
}

TEST_F(Cli, TrackerSpecAndCalibrateOptionsAreStrict) {
  // std::stoi read "96x" as 96.
  expect_refused(run_pourlab({"play", task_path("catch"), "--input", "tracker:/dev/null,baud=96x"}),
                 "baud: '96x' is not a whole number");
  expect_refused(run_pourlab({"calibrate", "/dev/null", "--gain", "0"}), "--gain must be > 0");
  expect_refused(run_pourlab({"calibrate", "/dev/null", "--gain", "nan"}), "--gain: 'nan' is not a finite");
  expect_refused(run_pourlab({"calibrate", "/dev/null", "--scene-a", "1", "x", "0"}), "--scene-a: 'x'");
  expect_refused(run_pourlab({"calibrate", "/dev/null", "--baud", "19200.5"}), "--baud: '19200.5'");
}

TEST_F(Cli, PlaySpeaksTheLanguageAskedForAndRefusesABadCode) {
  expect_refused(run_pourlab({"play", task_path("catch"), "--lang", "JA"}), "--lang 'JA' is not a language code");
  expect_refused(run_pourlab({"play", task_path("catch"), "--lang", "ja_JP"}), "--lang 'ja_JP'");
  const auto ja = run_pourlab({"play", task_path("catch"), "--lang", "ja", "--frames", "10"});
  EXPECT_NE(ja.out.find("流れを受ける"), std::string::npos) << ja.out << ja.err;
  const auto en = run_pourlab({"play", task_path("catch"), "--lang", "en", "--frames", "10"});
  EXPECT_NE(en.out.find("Catch the stream"), std::string::npos) << en.out << en.err;
}

TEST_F(Cli, GoodNumbersStillReadAsBefore) {
  // The whole range of a seed, negative angles, an explicit plus.
  const auto seed = run_pourlab({"sim", "paper", "--steps", "2", "--seed", "18446744073709551615", "--json"});
  ASSERT_EQ(seed.exit_code, 0) << seed.err;
  EXPECT_EQ(nlohmann::json::parse(seed.out)["seed"].get<std::uint64_t>(), 18446744073709551615ull);
  const auto v = run_pourlab({"vessel", "box:w=2,h=2,d=2", "--phi", "-30", "--theta", "+0", "--json"});
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(v.out)["phi"].get<double>(), -30);
  const auto steps = run_pourlab({"sim", "paper", "--steps", "3", "--json"});
  ASSERT_EQ(steps.exit_code, 0) << steps.err;
  EXPECT_EQ(nlohmann::json::parse(steps.out)["steps"].get<long>(), 3);
}

TEST_F(Cli, AReplayHeaderCountIsCheckedBeforeItSizesAnything) {
  const std::string text = slurp(recording());
  const auto from = text.find("\"samples\":");
  ASSERT_NE(from, std::string::npos);
  const std::string count = text.substr(from, text.find(',', from) - from);
  spit(dir_ / "big.replay", with_header(text, count, "\"samples\":1000000000000000000"));
  expect_refused(run_pourlab({"replay", (dir_ / "big.replay").string()}), "the header says 1000000000000000000 samples");
  // Within the cap but more than the file holds: reported where the samples run out.
  spit(dir_ / "more.replay", with_header(text, count, "\"samples\":5000000"));
  expect_refused(run_pourlab({"replay", (dir_ / "more.replay").string()}), "of the header's 5000000 samples: truncated");
}

// ---- finding 7: writers --------------------------------------------------------------------

TEST_F(Cli, RecordNeverReplacesAFifoOrASymlink) {
  const fs::path fifo = dir_ / "fifo.replay";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused(run_pourlab({"play", task_path("catch"), "--frames", "10", "--record", fifo.string()}),
                 "is a FIFO; refusing to replace it", 60);
  EXPECT_TRUE(fs::is_fifo(fifo));
  const fs::path target = dir_ / "target.txt", link = dir_ / "link.replay";
  spit(target, "keep me");
  fs::create_symlink(target, link);
  expect_refused(run_pourlab({"play", task_path("catch"), "--frames", "10", "--record", link.string()}),
                 "is a symlink; refusing to replace it", 60);
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(slurp(target), "keep me");
  EXPECT_FALSE(fs::exists(dir_ / "link.replay.tmp"));
}

TEST_F(Cli, BlessNeverReplacesASymlink) {
  const fs::path rec = recording();
  const fs::path target = dir_ / "elsewhere.json", link = dir_ / "x.expected.json";
  spit(target, "{}");
  fs::create_symlink(target, link);
  expect_refused(run_pourlab({"replay", rec.string(), "--expected", link.string(), "--bless"}),
                 "is a symlink; refusing to replace it", 60);
  EXPECT_EQ(slurp(target), "{}");
}

TEST_F(Cli, ATraceThatCannotBeWrittenIsAFailure) {
  // It exited 0 having written nothing.
  expect_refused(run_pourlab({"sim", "paper", "--steps", "200", "--trace", "/dev/full"}), "No space left on device",
                 30, 1);
  const auto ok = run_pourlab({"sim", "paper", "--steps", "200", "--trace", (dir_ / "t.csv").string()});
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const std::string csv = slurp(dir_ / "t.csv");
  EXPECT_EQ(csv.rfind("t_s,tilt_deg,", 0), 0u) << csv.substr(0, 80);
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 100);
}

// ---- finding 8: one-line messages ----------------------------------------------------------

TEST_F(Cli, MessagesQuoteWhatTheyEchoOnOneLine) {
  expect_refused(run_pourlab({"sim", "pa\nper"}), "unknown scene 'pa\\nper'");
  expect_refused(run_pourlab({"play", task_path("catch"), "--input", "joy\nstick"}), "invalid input 'joy\\nstick'");
  expect_refused(run_pourlab({"replay", (dir_ / "a\nb.replay").string()}), "a\\nb.replay: cannot open the replay");
  const auto huge = run_pourlab({"sim", std::string(100000, 'x')});
  expect_refused(huge, "unknown scene 'xxx");
  EXPECT_LT(huge.err.size(), 400u);
  // A replay with Windows line ends says so instead of "bad format version '1\r'".
  std::string text = slurp(recording()), crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  spit(dir_ / "crlf.replay", crlf);
  const auto r = run_pourlab({"replay", (dir_ / "crlf.replay").string()});
  expect_refused(r, "bad format version '1\\r'");
  EXPECT_NE(r.err.find("CRLF"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
}

// ---- finding 9: signed replays -------------------------------------------------------------

// An empty value (a variable that expanded to nothing) is refused, naming the option, for
// every command: read as not given, `--record ""` recorded nothing and said nothing.
TEST_F(Cli, AnEmptyValueIsRefusedNamingItsOption) {
  const std::string cup = task_path("catch");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"play", cup, "--record", "", "--frames", "2"}, "play: --record ''"},
      {{"play", cup, "--audio-out", "", "--frames", "2"}, "play: --audio-out ''"},
      {{"play", cup, "--settings", "", "--frames", "2"}, "play: --settings ''"},
      {{"play", cup, "--trainee", "", "--frames", "2"}, "play: --trainee ''"},
      {{"play", ""}, "play: task ''"},
      {{"replay", recording().string(), "--snapshot", ""}, "replay: --snapshot ''"},
      {{"records", "export", "--xapi", ""}, "export: --xapi ''"},
  };
  for (const auto& [args, named] : cases) {
    const auto r = run_pourlab(args);
    EXPECT_EQ(r.exit_code, 2) << named << ": " << r.err;
    EXPECT_TRUE(one_line(r.err)) << r.err;
    EXPECT_NE(r.err.find(named + ": an empty value"), std::string::npos) << r.err;
  }
  // A flag has no value to be empty, and an option given a value is untouched.
  EXPECT_LE(run_pourlab({"play", cup, "--frames", "2", "--mute"}).exit_code, 1);
}

TEST_F(Cli, ARecordingIsSignedAndAnEditIsSeen) {
  const fs::path rec = recording();
  struct stat st {};
  ASSERT_EQ(::stat((dir_ / "signing.key").c_str(), &st), 0) << "no key made on first use";
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  EXPECT_NE(slurp(rec).find("\nsignature hmac-sha256 "), std::string::npos);

  auto replay_json = [&](const fs::path& p) {
    const auto r = run_pourlab({"replay", p.string(), "--json"});
    EXPECT_LE(r.exit_code, 1) << r.err;
    return nlohmann::json::parse(r.out.empty() ? "{}" : r.out);
  };
  const auto as_recorded = replay_json(rec);
  EXPECT_EQ(as_recorded["signed"], true);
  EXPECT_EQ(as_recorded["matches"], true) << as_recorded["differences"];
  const auto human = run_pourlab({"replay", rec.string()});
  EXPECT_NE(human.out.find("\nsigned: yes"), std::string::npos) << human.out;

  // Edited with its checksums recomputed: the replay still matches, the signature does not.
  const std::string text = slurp(rec);
  spit(dir_ / "edited.replay", with_header(text, "\"engine\":\"", "\"engine\":\"x"));
  const auto edited = replay_json(dir_ / "edited.replay");
  EXPECT_EQ(edited["matches"], true);
  EXPECT_EQ(edited["signed"], false);
  // No signature at all: false.
  spit(dir_ / "unsigned.replay", text.substr(0, text.rfind("signature ")));
  EXPECT_EQ(replay_json(dir_ / "unsigned.replay")["signed"], false);
  // Another installation's key: cannot tell.
  ::setenv("POURLAB_KEY_FILE", (dir_ / "other.key").c_str(), 1);
  EXPECT_EQ(replay_json(rec)["signed"], "unknown key");
  const auto other = run_pourlab({"replay", rec.string()});
  EXPECT_NE(other.out.find("\nsigned: unknown key"), std::string::npos) << other.out;
}

TEST_F(Cli, ABadKeyFileIsRefusedBeforeThePlay) {
  spit(dir_ / "signing.key", "not a key\n");
  expect_refused(run_pourlab({"play", task_path("catch"), "--frames", "10", "--record", (dir_ / "r.replay").string()}),
                 "is not a pourlab signing key");
  EXPECT_FALSE(fs::exists(dir_ / "r.replay"));
}

}  // namespace
}  // namespace pourlab

namespace pourlab::app {
namespace {

TEST(SimFlow, AFlowSceneReportsItsBodyAndASceneWithoutOneIsAsBefore) {
  const auto dam = testing::run_pourlab({"sim", "dam", "--steps", "12", "--json"});
  ASSERT_EQ(dam.exit_code, 0) << dam.err;
  const auto j = nlohmann::json::parse(dam.out);
  EXPECT_EQ(j["bodies"][0]["name"], "basin");
  EXPECT_DOUBLE_EQ(j["ledger"]["in_bodies"].get<double>(), 20000.0);
  EXPECT_EQ(j["ledger"]["error_quanta"].get<long>(), 0);
  const auto paper = testing::run_pourlab({"sim", "paper", "--steps", "12", "--json"});
  ASSERT_EQ(paper.exit_code, 0) << paper.err;
  const auto p = nlohmann::json::parse(paper.out);
  EXPECT_FALSE(p.contains("bodies"));
  EXPECT_FALSE(p["ledger"].contains("in_bodies"));
  const auto bad = testing::run_pourlab({"sim", "channel", "--set", "crest=-1"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--set crest"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace pourlab::app
