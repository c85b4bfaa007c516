// The instructor's settings (app/instructor_settings.hpp): the file, its bad forms named by
// file and key, the volumes hidden on the HUD, and the game keeping to them.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/instructor_settings.hpp"
#include "app/support_game.hpp"
#include "core/errors.hpp"

namespace pourlab::app {
namespace {

namespace fs = std::filesystem;

TEST(InstructorSettings, AFileSetsEachKeyAndLeavesTheRestAtTheirDefaults) {
  const auto s = parse_settings(R"({"hide_volumes": true, "max_attempts": 3})", "station.json");
  EXPECT_TRUE(s.hide_volumes);
  EXPECT_TRUE(s.allow_pause);
  EXPECT_EQ(s.max_attempts, 3);
  EXPECT_FALSE(parse_settings(R"({"allow_pause": false})", "s.json").allow_pause);
  EXPECT_EQ(parse_settings("{}", "s.json").max_attempts, 0);
}

TEST(InstructorSettings, ABadFileIsOneLineNamingTheFileAndTheKey) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {R"({"hide_volume": true})", "key 'hide_volume': unknown setting"},
      {R"({"allow_pause": "no"})", "key 'allow_pause': must be true or false"},
      {R"({"max_attempts": -1})", "key 'max_attempts': must be a whole number from 0"},
      {R"({"max_attempts": 2.5})", "key 'max_attempts': must be a whole number from 0"},
      {R"({"max_attempts": 1001})", "key 'max_attempts': must be a whole number from 0"},
      {R"([1, 2])", "must be one JSON object"},
      {R"({"hide_volumes": tru)", "not valid JSON"},
  };
  for (const auto& [text, message] : bad) {
    try {
      parse_settings(text, "station.json");
      ADD_FAILURE() << text << " was accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("station.json: ", 0), 0u) << m;
      EXPECT_NE(m.find(message), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
  EXPECT_THROW(load_settings("/nonexistent/station.json"), InputError);
}

TEST(InstructorSettings, HiddenVolumesKeepOnlyTheMarks) {
  const std::vector<view::Mark> marks = {{1, 200, "200 cc"}};
  const auto out = hide_volumes({"Beaker: 153 cc (mark 200 cc)", "Cup: 40.5 ml", "3 taps, 12 s left", "spilled 0cc"}, marks);
  EXPECT_EQ(out, (std::vector<std::string>{"Beaker: -- cc (mark 200 cc)", "Cup: -- ml", "3 taps, 12 s left", "spilled --cc"}));
}

// The game with the settings on: the HUD hides the volume, space does not pause, and the
// second attempt of a one-attempt exercise is refused with a card (r is not offered).
TEST(InstructorSettings, TheGameHidesVolumesRefusesPauseAndCountsAttempts) {
  const fs::path dir = fs::temp_directory_path() / "pourlab_settings_game_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "a.lua") << R"(local task = { title = "Settings", brief = "b", time_limit = 0.3 }
function task.setup(scene) scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10", position = { 0, 0, 0 }, held = true } end
function task.update(scene, dt) scene:hud("Cup: 12.5 cc") end
function task.score(scene) return { score = 10, passed = false, breakdown = {} } end
return task
)";
  std::ostringstream log;
  GameOptions g;
  g.tasks = {dir / "a.lua"};
  g.scripts_dir = fs::path(POURLAB_SOURCE_ROOT) / "scripts";
  g.log = &log;
  g.screen_frame = std::chrono::milliseconds(0);
  g.settings.hide_volumes = true;
  g.settings.allow_pause = false;
  g.settings.max_attempts = 1;
  struct Display final : view::Display {
    std::vector<view::Overlay> seen;
    int step = 0;
    std::string describe() const override { return "window"; }
    bool wants_frame() const override { return true; }
    view::Controls present(const liquid::World&, const view::Overlay& o) override {
      seen.push_back(o);
      view::Controls c;
      if (seen.size() > 100000) c.quit = true;
      if (o.screen == "menu") (step == 0 ? c.select : c.back) = true;
      if (o.screen == "start") c.select = true;
      if (o.screen == "play") c.pause_toggled = c.restart = true;  // neither is allowed
      if (o.screen == "result") {
        c.restart = true;  // again: but the one attempt is used
        step = 1;
      }
      if (o.screen == "locked") c.select = true;
      return c;
    }
    void begin_scene() override {}
    double last_drawing_ms() const override { return 0; }
    std::unique_ptr<task::PoseInput> make_input(std::string_view) override {
      struct Still final : task::PoseInput {
        std::string name() const override { return "mouse"; }
        task::InputSample sample(double, const geometry::Pose& p) override { return {p, true, {}, {}}; }
      };
      return std::make_unique<Still>();
    }
    void close(const liquid::World&, const view::Overlay&) override {}
  } d;
  run_game(g, d);
  bool hidden = false, locked = false;
  for (const auto& o : d.seen) {
    if (o.screen == "play") {
      EXPECT_FALSE(o.paused);
      EXPECT_EQ(o.keys.find("space: pause"), std::string::npos) << o.keys;
      EXPECT_EQ(o.keys.find("r: start again"), std::string::npos) << o.keys;
      for (const auto& l : o.lines) {
        EXPECT_EQ(l.find("12.5"), std::string::npos) << l;
        hidden = hidden || l == "Cup: -- cc";
      }
    }
    if (o.screen == "locked") {
      locked = true;
      ASSERT_TRUE(o.card.has_value());
      EXPECT_EQ(o.card->headline, "No attempts left");
    }
  }
  EXPECT_TRUE(hidden);
  EXPECT_TRUE(locked);
  std::vector<std::string> words;
  std::istringstream in(log.str());
  for (std::string l; std::getline(in, l);) words.push_back(l.substr(0, l.find(' ')));
  EXPECT_EQ(words, (std::vector<std::string>{"menu", "play", "card", "go", "result", "play", "no", "menu", "quit"}));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pourlab::app
