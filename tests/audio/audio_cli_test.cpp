// pourlab play --audio-out end to end (issue 18): a cylinder filling under a tap, headless.
// The WAV's dominant frequency in windows along the fill rises, and matches the quarter-wave
// formula for the air column of that moment (the task prints the level every 0.05 s) within
// 3 %; two runs give the same bytes; the sound changes no simulation result; a bad path is
// exit 2 naming the option.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "audio/audio.hpp"
#include "run_command.hpp"
#include "spectrum.hpp"

namespace pourlab::audio {
namespace {

using testing::run_pourlab;

const std::string kTask = std::string(POURLAB_SOURCE_ROOT) + "/tests/audio/fill_cylinder.lua";
constexpr double kRimAboveC = 7.0, kMouthRadius = 3.0;  // cylinder:r=3,h=14 at C = 0

std::string temp_wav(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("pourlab_audio_" + std::to_string(::getpid()) + "_" + name)).string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The samples of a mono 16-bit WAV this command wrote (its canonical 44-byte header checked).
std::vector<float> read_wav(const std::string& bytes) {
  EXPECT_GE(bytes.size(), 44u);
  EXPECT_EQ(bytes.substr(0, 4), "RIFF");
  EXPECT_EQ(bytes.substr(36, 4), "data");
  std::vector<float> x;
  for (std::size_t i = 44; i + 1 < bytes.size(); i += 2) {
    const auto lo = static_cast<unsigned char>(bytes[i]), hi = static_cast<unsigned char>(bytes[i + 1]);
    x.push_back(static_cast<float>(static_cast<std::int16_t>(lo | (hi << 8))) / 32767.0f);
  }
  return x;
}

// "…: audio-test t=1.2500 level=-5.12345" lines of stderr: time -> level.
std::map<double, double> levels(const std::string& err) {
  std::map<double, double> m;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);) {
    const auto at = line.find("audio-test t=");
    if (at == std::string::npos) continue;
    double t = 0, level = 0;
    if (std::sscanf(line.c_str() + at, "audio-test t=%lf level=%lf", &t, &level) == 2) m[t] = level;
  }
  return m;
}

TEST(AudioOut, AFillingCylindersPitchRisesAndFollowsTheFormula) {
  const std::string wav = temp_wav("fill.wav");
  const auto r = run_pourlab({"play", kTask, "--input", "still", "--audio-out", wav, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto x = read_wav(slurp(wav));
  EXPECT_EQ(x.size(), static_cast<std::size_t>(12 * kSampleRate));  // the task's 12 s
  const auto level_at = levels(r.err);
  ASSERT_GT(level_at.size(), 200u);
  double last = 0, worst = 0;
  // Windows of 0.15 s centred on whole half seconds from 1 s (the stream has arrived) to
  // 11.5 s; the air column at the centre, from the level printed then.
  for (double centre = 1.0; centre <= 11.5; centre += 0.5) {
    const auto it = level_at.lower_bound(centre - 1e-6);
    ASSERT_NE(it, level_at.end());
    const double want = resonance_hz(kRimAboveC - it->second, kMouthRadius);
    const auto first = static_cast<std::size_t>((centre - 0.075) * kSampleRate);
    const std::span<const float> window(x.data() + first, static_cast<std::size_t>(0.15 * kSampleRate));
    const double got = audio_test::dominant_hz(window, kSampleRate, 100, 12000, 2048);
    EXPECT_NEAR(got, want, 0.03 * want) << "at " << centre << " s, air column " << kRimAboveC - it->second << " cm";
    EXPECT_GT(got, last) << "at " << centre << " s the pitch did not rise";
    worst = std::max(worst, std::abs(got / want - 1));
    last = got;
  }
  std::printf("worst pitch error %.2f %% over 22 windows, %.0f Hz at 11.5 s\n", 100 * worst, last);  // docs/audio.md
  EXPECT_GT(last, 2.5 * resonance_hz(14, kMouthRadius));  // from about 540 Hz to over 1350
  std::filesystem::remove(wav);
}

TEST(AudioOut, TwoRunsSameBytesAndTheSoundChangesNoResult) {
  const std::string a = temp_wav("a.wav"), b = temp_wav("b.wav");
  const auto ra = run_pourlab({"play", kTask, "--input", "still", "--frames", "240", "--audio-out", a, "--json"});
  const auto rb = run_pourlab({"play", kTask, "--input", "still", "--frames", "240", "--audio-out", b, "--json"});
  const auto rn = run_pourlab({"play", kTask, "--input", "still", "--frames", "240", "--json"});
  // --mute takes away the device, not the file: the same bytes again.
  const std::string m = temp_wav("m.wav");
  EXPECT_EQ(run_pourlab({"play", kTask, "--input", "still", "--frames", "240", "--audio-out", m, "--mute"}).exit_code, 0);
  EXPECT_TRUE(slurp(m) == slurp(a)) << "--mute changed the WAV";
  std::filesystem::remove(m);
  ASSERT_EQ(ra.exit_code, 0) << ra.err;
  const std::string wa = slurp(a);
  EXPECT_EQ(wa.size(), 44u + 2u * 4u * kSampleRate);  // 240 frames of 1/60 s
  EXPECT_TRUE(wa == slurp(b)) << "two runs wrote different WAVs";
  EXPECT_EQ(nlohmann::json::parse(ra.out)["state_hash"], nlohmann::json::parse(rn.out)["state_hash"]);
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

// pourlab replay --audio-out: a recorded session's sound is the recorded play's, byte for
// byte -- for a task that holds no vessel (the cylinder under the tap reads no sample: a slot
// is still a step) and for one whose held cup the demo moves (catch).
TEST(AudioOut, AReplaysSoundIsTheRecordedPlaysByteForByte) {
  struct Case {
    std::string task, input;
  };
  for (const Case& c : {Case{kTask, "still"}, Case{"catch", "demo"}}) {
    const std::string rec = temp_wav("r.replay"), played = temp_wav("played.wav"), replayed = temp_wav("replayed.wav");
    const auto p = run_pourlab({"play", c.task, "--input", c.input, "--frames", "300", "--record", rec, "--audio-out", played});
    ASSERT_NE(p.exit_code, 2) << p.err;
    const auto r = run_pourlab({"replay", rec, "--audio-out", replayed, "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(nlohmann::json::parse(r.out)["matches"].get<bool>());
    const std::string a = slurp(played), b = slurp(replayed);
    EXPECT_EQ(a.size(), 44u + 2u * 5u * kSampleRate) << c.task;  // 300 frames of 1/60 s
    EXPECT_TRUE(a == b) << c.task << ": the replay's WAV differs from the play's";
    bool sound = false;
    for (float x : read_wav(b)) sound = sound || std::abs(x) > 0.01f;
    EXPECT_TRUE(sound) << c.task << ": the replay is silent";
    for (const auto& f : {rec, played, replayed}) std::filesystem::remove(f);
  }
  const auto bad = run_pourlab({"replay", "/nonexistent.replay", "--audio-out", "/no/such/folder/x.wav"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--audio-out '/no/such/folder/x.wav'"), std::string::npos) << bad.err;
}

TEST(AudioOut, APathThatCannotTakeTheFileIsExitTwoNamingIt) {
  for (const std::string bad : {"/no/such/folder/x.wav", "/tmp"}) {
    const auto r = run_pourlab({"play", kTask, "--input", "still", "--audio-out", bad});
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("--audio-out '" + bad + "'"), std::string::npos) << r.err;
    EXPECT_LT(r.seconds, 2.0);
  }
  const auto w = run_pourlab({"play", kTask, "--input", "still", "--audio-out", temp_wav("w.wav"), "--watch"});
  EXPECT_EQ(w.exit_code, 2) << w.err;
  EXPECT_NE(w.err.find("--audio-out"), std::string::npos) << w.err;
}

}  // namespace
}  // namespace pourlab::audio
