// Authoring from the command line (issue 16): --json on failure, check playing the whole
// demo and the idle trainee, and --input still.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

#include "run_command.hpp"

namespace pourlab {
namespace {

using testing::run_pourlab;
using testing::write_temp_task;

// A held cup over a beaker; `score` and `update` are the test's. The demo pours from 2 s.
std::string task_with(const std::string& update, const std::string& score) {
  return R"(local poses = require("poses")
local task = { title = "t", brief = "b", time_limit = 6 }
function task.setup(scene)
  scene:add_vessel { name = "beaker", shape = "cylinder:r=4.5,h=14,wall=0.2", position = { 0, 0, 0 } }
  scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10,wall=0.3", position = { -9, 14, 0 },
                     held = true, contents = { water = 100 }, pour_model = "weir" }
end
local pour = poses.pourer { vessel = "cup", over = { 0, 0 }, y = 14, amount = 100, start = 0.5,
                            travel = 1.0, fast = 50, slow = 20, near = 20 }
function task.demo(scene, t) return pour(scene, t) end
function task.update(scene, dt)
)" + update + R"(
end
function task.score(scene)
  local v = scene:vessel("beaker"):volume()
)" + score + R"(
end
return task
)";
}

const char* kFairScore = R"(return { score = math.min(100, v), passed = v > 80,
           breakdown = { { what = "poured", value = v, unit = "cc", points = math.min(100, v), max = 100 } } })";

TEST(JsonOnFailure, CheckAndPlayPrintOneErrorObject) {
  const auto bad = write_temp_task("syntax_bad", "local task = {\n  title = 'x',\n  brief = \n");
  for (const char* cmd : {"check", "play"}) {
    const auto r = run_pourlab({cmd, bad, "--json"});
    EXPECT_EQ(r.exit_code, 2) << cmd << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j.contains("error")) << r.out;
    EXPECT_NE(j["error"]["file"].get<std::string>().find("syntax_bad.lua"), std::string::npos) << r.out;
    EXPECT_GT(j["error"]["line"].get<int>(), 0) << r.out;
    EXPECT_FALSE(j["error"]["message"].get<std::string>().empty());
    EXPECT_NE(r.err.find("syntax_bad.lua:"), std::string::npos) << "stderr keeps the line: " << r.err;
  }
  // An error that names no file line: file and line are null, the exit code the same.
  const auto missing = run_pourlab({"play", "/nonexistent/task.lua", "--json"});
  EXPECT_EQ(missing.exit_code, 2);
  const auto j = nlohmann::json::parse(missing.out);
  EXPECT_TRUE(j["error"]["file"].is_null());
  EXPECT_NE(j["error"]["message"].get<std::string>().find("/nonexistent/task.lua"), std::string::npos);
  // Without --json stdout stays empty.
  EXPECT_TRUE(run_pourlab({"play", "/nonexistent/task.lua"}).out.empty());
}

TEST(CheckWholeDemo, PassesAFairTask) {
  const auto r = run_pourlab({"check", write_temp_task("fair", task_with("", kFairScore)), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["passed_then"].get<bool>());
  EXPECT_NEAR(j["seconds_run"].get<double>(), 6.0, 0.01);  // the whole demo, not 3 s
  EXPECT_LE(j["idle_score"].get<double>(), 10.0);
}

TEST(CheckWholeDemo, AnUpdateErrorLateInTheDemoFailsWithItsTime) {
  const auto file = write_temp_task("late_error", task_with("  if scene:time() > 4.5 then error('late boom') end", kFairScore));
  const auto r = run_pourlab({"check", file});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find("late_error.lua:12: late boom in update() at t = 4.5 s of the demo"), std::string::npos) << r.err;
  // --quick runs today's 3 s and does not reach it.
  EXPECT_EQ(run_pourlab({"check", file, "--quick"}).exit_code, 0);
}

TEST(CheckWholeDemo, ADemoThatDoesNotPassFailsNamingTheItems) {
  const auto r = run_pourlab({"check", write_temp_task("never", task_with("", R"(return { score = 30, passed = false,
    breakdown = { { what = "poured", value = v, unit = "cc", points = 30, max = 100 },
                  { what = "style", points = 0, max = 5 } } })"))});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("the demo does not pass: it scores 30.0; it lost most on poured 30.0/100.0"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("style 0.0/5.0"), std::string::npos) << r.err;
}

TEST(CheckWholeDemo, ADemoFasterThanAHandFailsWithItsTime) {
  // The cup is carried 24 cm in one step at 3 s: 28.8 m/s.
  const std::string jumpy = R"(local task = { title = "t", brief = "b", time_limit = 5 }
function task.setup(scene)
  scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10", position = { 0, 0, 0 }, held = true }
end
function task.demo(scene, t) return { x = t < 3 and 0 or 24, y = 0, z = 0 } end
function task.score(scene)
  local x = scene:vessel("cup"):position()
  return { score = x > 20 and 50 or 0, passed = x > 20 }
end
return task
)";
  const auto r = run_pourlab({"check", write_temp_task("jumpy", jumpy)});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find("jumpy.lua: the demo moves the held vessel at 28.8 m/s at t = 3.00 s, faster than a hand (2.0 m/s)"),
            std::string::npos) << r.err;
  // A smooth one of the same distance passes (smoothstep over 1 s: at most 0.36 m/s).
  std::string smooth = jumpy;
  smooth.replace(smooth.find("t < 3 and 0 or 24"), 17, "24 * require('poses').smoothstep(t - 2.5)");
  const auto ok = run_pourlab({"check", write_temp_task("smooth", smooth)});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST(CheckWholeDemo, AnIdleTraineeWhoScoresFails) {
  const auto r = run_pourlab({"check", write_temp_task("generous", task_with("", R"(local s = 100 - math.abs(v - 100) * 0.1
    return { score = s, passed = v > 80, breakdown = { { what = "nothing spilled", points = s, max = 100 } } })"))});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("an idle trainee (--input still) scores 90.0, over 10.0; it earns nothing spilled 90.0/100.0"),
            std::string::npos)
      << r.err;
}

TEST(StillInput, KeepsTheCupWhereTheScenePutItAndReplays) {
  const auto file = write_temp_task("still", task_with("", kFairScore));
  const auto rec = (std::filesystem::temp_directory_path() / "pourlab_still_test.replay").string();
  const auto r = run_pourlab({"play", file, "--input", "still", "--json", "--record", rec});
  EXPECT_EQ(r.exit_code, 1) << r.err;  // nothing poured: not passed
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["score"].get<double>(), 0);
  EXPECT_EQ(j["finished"], "time");
  const auto replay = run_pourlab({"replay", rec, "--task", file});
  EXPECT_NE(replay.out.find("matches the recording"), std::string::npos) << replay.err << replay.out;
  std::filesystem::remove(rec);
}

// A recording writes a sample for every step slot, also while no vessel is held; the replay
// steps past those (PoseInput::skip), so a cup taken up only later gets the recorded poses
// from then on, not the recording's first ones -- and a recording stopped by --frames stops
// its replay at the same slot.
TEST(Replay, AVesselTakenUpLaterReplaysTheRecordedPoses) {
  const auto file = write_temp_task("later", R"(
local task = { title = 'Later', brief = 'b', time_limit = 2 }
function task.setup(scene)
  scene:add_vessel { name = 'cup', shape = 'cylinder:r=4,h=10', position = { 0, 0, 0 } }
  scene:add_tap { name = 'tap', position = { 0, 25, 0 }, rate = 30 }
end
function task.update(scene, dt)
  if scene:time() > 0.5 and not scene:held() then scene:hold(scene:vessel('cup')) end
end
function task.demo(scene, t) return { x = 6 * math.sin(3 * t), y = 0, z = 0 } end
function task.score(scene) return { score = scene:vessel('cup'):volume() / 10, passed = true } end
return task
)");
  const auto rec = (std::filesystem::temp_directory_path() / "pourlab_later_test.replay").string();
  for (const char* frames : {"0", "90"}) {
    const auto r = run_pourlab({"play", file, "--input", "demo", "--frames", frames, "--json", "--record", rec});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto replay = run_pourlab({"replay", rec, "--json"});
    EXPECT_EQ(replay.exit_code, 0) << replay.err << replay.out;
    const auto j = nlohmann::json::parse(replay.out);
    EXPECT_TRUE(j["matches"].get<bool>()) << "--frames " << frames << ": " << j["differences"].dump();
    EXPECT_EQ(j["state_hash"], nlohmann::json::parse(r.out)["state_hash"]);
  }
  std::filesystem::remove(rec);
}

TEST(New, WritesAStartingTaskThatPassesTheCheckAndNeverOverwrites) {
  const auto dir = std::filesystem::temp_directory_path() / "pourlab_new_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto file = (dir / "fill_glasses").string();
  const auto r = run_pourlab({"new", file});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto check = run_pourlab({"check", file + ".lua", "--json"});
  EXPECT_EQ(check.exit_code, 0) << check.err << check.out;
  const auto again = run_pourlab({"new", file});
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("exists already"), std::string::npos) << again.err;
  for (const char* bad : {"Bad Name", "../x y", "9lives", ""}) {
    const auto b = run_pourlab({"new", (dir / bad).string()});
    EXPECT_EQ(b.exit_code, 2) << bad;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pourlab
