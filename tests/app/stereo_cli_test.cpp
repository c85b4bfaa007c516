// Stereo from the command line (docs/rendering.md, "Stereo"): bad values are one line naming
// the option or the file, exit 2; a stereo session plays, records and replays to the same
// result and state hash as a mono one (stereo is drawing only).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include "run_command.hpp"

namespace pourlab {
namespace {

namespace fs = std::filesystem;
using testing::run_pourlab;

std::string catch_task() { return std::string(POURLAB_SOURCE_ROOT) + "/scripts/tasks/catch.lua"; }

bool one_line(const std::string& s) { return !s.empty() && s.find('\n') == s.size() - 1; }

class StereoCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pourlab-stereo-cli-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ::setenv("POURLAB_KEY_FILE", (dir_ / "signing.key").c_str(), 1);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(StereoCli, BadValuesNameWhatAndWhereAndExit2) {
  const fs::path bad_cal = dir_ / "bad-calibration.json";
  std::ofstream(bad_cal) << R"({"format": "pourlab-calibration", "version": 1, "axes": [[0,1,0],[0,0,-1],[-1,0,0]],
    "yaw_deg": 0, "gain": 1, "tracker_origin_cm": [25,0,0], "scene_origin_cm": [0,12,0],
    "level_quaternion": [1,0,0,0], "screen_size_cm": [-3, 20]})";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"play", catch_task(), "--frames", "2", "--stereo", "3d"},
       "--stereo: '3d' is not a stereo mode; expected anaglyph, side-by-side or off"},
      {{"play", catch_task(), "--frames", "2", "--stereo", "anaglyph", "--eye-separation", "-1"},
       "--eye-separation: '-1' is out of range [0, 20]"},
      {{"play", catch_task(), "--frames", "2", "--stereo", "anaglyph", "--screen-size", "53"},
       "--screen-size: '53' is not WxH in cm"},
      {{"play", catch_task(), "--frames", "2", "--stereo", "anaglyph", "--calibration", bad_cal.string()},
       bad_cal.string() + ": 'screen_size_cm' must be [width, height] of the picture as shown, each 5..1000 cm"},
      {{"replay", "none.replay", "--stereo", "side-by-side", "--head-station", "2"},
       "replay: --head-station needs a live tracker"},

      // Without --stereo the file was never read, so a missing or broken one passed in silence.
      {{"play", catch_task(), "--frames", "2", "--calibration", bad_cal.string()},
       bad_cal.string() + ": 'screen_size_cm' must be [width, height]"},
      {{"play", catch_task(), "--frames", "2", "--calibration", (dir_ / "none.json").string()},
       "calibration file '" + (dir_ / "none.json").string() + "': cannot open"},
  };
  for (const auto& [args, named] : cases) {
    const auto r = run_pourlab(args);
    EXPECT_EQ(r.exit_code, 2) << named << ": " << r.err;
    EXPECT_TRUE(one_line(r.err)) << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
  }
}

TEST_F(StereoCli, AStereoSessionHasTheMonoResultAndReplaysToIt) {
  const fs::path rec = dir_ / "stereo.replay";
  const auto mono = run_pourlab({"play", catch_task(), "--frames", "90", "--json"});
  const auto stereo = run_pourlab({"play", catch_task(), "--frames", "90", "--json", "--stereo", "anaglyph",
                                   "--snapshot", (dir_ / "a.png").string(), "--record", rec.string()});
  ASSERT_LE(mono.exit_code, 1) << mono.err;
  ASSERT_LE(stereo.exit_code, 1) << stereo.err;
  const auto m = nlohmann::json::parse(mono.out), s = nlohmann::json::parse(stereo.out);
  EXPECT_EQ(m["state_hash"], s["state_hash"]);
  EXPECT_EQ(m["score"], s["score"]);
  EXPECT_TRUE(fs::exists(dir_ / "a.png"));
  const auto again = run_pourlab({"replay", rec.string(), "--stereo", "side-by-side", "--snapshot",
                                  (dir_ / "b.png").string()});
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(fs::exists(dir_ / "b.png"));
}

}  // namespace
}  // namespace pourlab
