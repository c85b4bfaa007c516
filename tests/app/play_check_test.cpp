// pourlab play and pourlab check on the real exercises: exit codes and the --json shape.
#include <gtest/gtest.h>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace pourlab {
namespace {

using testing::run_pourlab;

std::string task_path(const std::string& name) { return std::string(POURLAB_SOURCE_ROOT) + "/scripts/tasks/" + name + ".lua"; }

class PlayDemo : public ::testing::TestWithParam<const char*> {};

TEST_P(PlayDemo, PassesWithJsonShape) {
  const auto r = run_pourlab({"play", task_path(GetParam()), "--input", "demo", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"task", "score", "passed", "breakdown", "ledger", "frames", "sim_ms_per_step"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["task"], std::string("scripts/tasks/") + GetParam() + ".lua");
  EXPECT_TRUE(j["passed"].get<bool>());
  EXPECT_GE(j["score"].get<double>(), 0);
  EXPECT_LE(j["score"].get<double>(), 100);
  EXPECT_TRUE(j["breakdown"].is_array());
  EXPECT_GT(j["frames"].get<long>(), 0);
  EXPECT_EQ(j["ledger"]["error"].get<double>(), 0);
  for (const char* key : {"emitted", "in_vessels", "in_flight", "spilled", "drained", "caught", "poured"})
    EXPECT_TRUE(j["ledger"].contains(key)) << key;
}

INSTANTIATE_TEST_SUITE_P(Exercises, PlayDemo,
                         ::testing::Values("catch", "pour_to_mark", "skim", "share_stock", "dilution", "titration",
                                           "fill_line", "carry_soup", "ladle_soup"));

TEST(Play, FramesCapStopsEarlyAndFailsHonestly) {
  const auto r = run_pourlab({"play", task_path("catch"), "--frames", "30", "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"].get<long>(), 30);
  EXPECT_EQ(j["finished"], "frames");
  EXPECT_FALSE(j["passed"].get<bool>());
}

TEST(Play, HumanOutputGivesTheVerdictAndTheMeasures) {
  const auto r = run_pourlab({"play", task_path("pour_to_mark")});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("PASSED"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" cc"), std::string::npos) << r.out;
}

TEST(Play, SameSeedSameStateHash) {
  const auto a = nlohmann::json::parse(run_pourlab({"play", task_path("skim"), "--seed", "3", "--json"}).out);
  const auto b = nlohmann::json::parse(run_pourlab({"play", task_path("skim"), "--seed", "3", "--json"}).out);
  EXPECT_EQ(a["state_hash"], b["state_hash"]);
  EXPECT_EQ(a["score"], b["score"]);
}

// --liquid-look changes the picture, never the session: the same state hash and score with
// either look, a different snapshot; a bad look exits 2 naming the option.
TEST(Play, TheLiquidLookChangesThePictureNotTheResult) {
  const std::string dir = ::testing::TempDir();
  auto play = [&](const std::string& look) {
    const auto r = run_pourlab({"play", task_path("catch"), "--frames", "120", "--json", "--display", "offscreen",
                                "--size", "640x360", "--liquid-look", look, "--snapshot", dir + "/look_" + look + ".png"});
    EXPECT_EQ(r.exit_code, 1) << r.err;  // 120 frames: stopped before the end
    return nlohmann::json::parse(r.out);
  };
  const auto fluid = play("fluid"), beads = play("beads");
  EXPECT_EQ(fluid["state_hash"], beads["state_hash"]);
  EXPECT_EQ(fluid["score"], beads["score"]);
  auto bytes = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string a = bytes(dir + "/look_fluid.png"), b = bytes(dir + "/look_beads.png");
  EXPECT_FALSE(a.empty());
  EXPECT_NE(a, b) << "the two looks drew the same picture";
  const auto bad = run_pourlab({"play", task_path("catch"), "--liquid-look", "water"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--liquid-look"), std::string::npos) << bad.err;
}

TEST(Play, BadArgumentsExitTwo) {
  EXPECT_EQ(run_pourlab({"play", task_path("catch"), "--input", "joystick"}).exit_code, 2);
  EXPECT_EQ(run_pourlab({"play", task_path("catch"), "--frames", "-3"}).exit_code, 2);
  EXPECT_EQ(run_pourlab({"play", task_path("catch"), "--input", "mouse", "--display", "offscreen"}).exit_code, 2);
  const auto missing = run_pourlab({"play", "/nonexistent/task.lua"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/task.lua"), std::string::npos) << missing.err;
  EXPECT_EQ(run_pourlab({"play", task_path("catch"), "--input", "replay:/nonexistent.replay"}).exit_code, 2);
  // The menu is a window's: headless it is bad usage, with the way out in the message.
  for (const auto& args : {std::vector<std::string>{"play"}, std::vector<std::string>{"play", task_path("catch"), "--menu"}}) {
    const auto menu = run_pourlab(args);
    EXPECT_EQ(menu.exit_code, 2);
    EXPECT_NE(menu.err.find("the menu needs a window"), std::string::npos) << menu.err;
    EXPECT_NE(menu.err.find("give a TASK to play headless"), std::string::npos) << menu.err;
  }
  EXPECT_EQ(run_pourlab({"play", "--tasks", "/nonexistent-folder"}).exit_code, 2);
}

TEST(Check, ExercisesPassTheCheck) {
  for (const char* t : {"catch", "pour_to_mark", "skim", "share_stock", "dilution", "titration", "fill_line", "carry_soup", "ladle_soup"}) {
    const auto r = run_pourlab({"check", task_path(t)});
    EXPECT_EQ(r.exit_code, 0) << t << ": " << r.err;
    EXPECT_NE(r.out.find(std::string("scripts/tasks/") + t + ".lua: ok"), std::string::npos) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << "one line: " << r.out;
  }
  const auto j = nlohmann::json::parse(run_pourlab({"check", task_path("catch"), "--json"}).out);
  EXPECT_TRUE(j["ok"].get<bool>());
  EXPECT_EQ(j["vessels"].get<int>(), 1);
  EXPECT_EQ(j["taps"].get<int>(), 2);
}

}  // namespace
}  // namespace pourlab
