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
      // nlohmann's out_of_range, not parse_error: was "internal error", exit 1.
      {R"({"max_attempts": 1e999})", "holds a number too large for a double"},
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

TEST(InstructorSettings, HiddenVolumesHoldOnTheResultCard) {
  const std::vector<view::Mark> marks = {{0, 200, "200 cc"}};
  render::Card c;
  c.paragraphs = {"The time ran out (20 s).", "To pass: end within 10 cc of the 200 cc mark."};
  c.table = {{"distance from the mark (12 cc over the 200 cc mark)", "12.0 cc", "13 / 20"}, {"spilled", "0.0 cc", "40 / 40"}};
  c.hints = {"12 cc over the 200 cc mark: lost 7 of 20"};
  c.plot = render::CardPlot{{0, 1}, {0, 212}, 200, "Your pour"};
  hide_card_volumes(c, marks, "en");
  EXPECT_EQ(c.paragraphs[1], "To pass: end within -- cc of the 200 cc mark.");
  EXPECT_EQ(c.table[0], (std::vector<std::string>{"distance from the mark (-- cc over the 200 cc mark)", "-- cc", "13 / 20"}));
  EXPECT_EQ(c.table[1][1], "-- cc");
  EXPECT_EQ(c.hints[0], "-- cc over the 200 cc mark: lost 7 of 20") << "how far in words, against the mark";
  EXPECT_TRUE(c.plot->hide_scale);
  ASSERT_FALSE(c.notes.empty());
  EXPECT_NE(c.notes.back().find("hidden"), std::string::npos) << c.notes.back();
  render::Card j;
  hide_card_volumes(j, marks, "ja");
  EXPECT_EQ(j.notes.back().rfind("この練習台では", 0), 0u) << j.notes.back();
}

// The game with the settings on, as a trainee meets it: what each screen showed.
std::vector<view::Overlay> play_with_settings(const std::string& language) {
  const fs::path dir = fs::temp_directory_path() / ("pourlab_settings_game_test_" + language);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "a.lua") << R"(local task = { title = "Settings", brief = "b", time_limit = 0.3 }
function task.setup(scene)
  local cup = scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10", position = { 0, 0, 0 }, held = true }
  cup:add_mark(200, "200 cc")
end
function task.update(scene, dt) scene:hud("Cup: 12.5 cc") end
function task.score(scene) return { score = 10, passed = false, breakdown = {
  { what = "distance from the mark", note = "187.5 cc under the 200 cc mark", value = 187.5, unit = "cc", points = 0, max = 60,
    hint = "you stopped 187.5 cc under the 200 cc mark: pour on" } } } end
return task
)";
  std::ostringstream log;
  GameOptions g;
  g.tasks = {dir / "a.lua"};
  g.scripts_dir = fs::path(POURLAB_SOURCE_ROOT) / "scripts";
  g.log = &log;
  g.language = language;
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
  std::vector<std::string> words;
  std::istringstream in(log.str());
  for (std::string l; std::getline(in, l);) words.push_back(l.substr(0, l.find(' ')));
  EXPECT_EQ(words, (std::vector<std::string>{"menu", "play", "card", "go", "result", "play", "no", "menu", "quit"}));
  fs::remove_all(dir);
  return d.seen;
}

// The HUD hides the volume, space does not pause, the result card shows no exact cc, and
// the second attempt of a one-attempt exercise is refused with a card (r is not offered).
TEST(InstructorSettings, TheGameHidesVolumesRefusesPauseAndCountsAttempts) {
  bool hidden = false, result = false, locked = false;
  for (const auto& o : play_with_settings("en")) {
    if (o.screen == "play") {
      EXPECT_FALSE(o.paused);
      EXPECT_EQ(o.keys.find("space: pause"), std::string::npos) << o.keys;
      EXPECT_EQ(o.keys.find("r: start again"), std::string::npos) << o.keys;
      for (const auto& l : o.lines) {
        EXPECT_EQ(l.find("12.5"), std::string::npos) << l;
        hidden = hidden || l == "Cup: -- cc";
      }
    }
    if (o.screen == "result") {
      result = true;
      ASSERT_TRUE(o.card.has_value());
      ASSERT_EQ(o.card->table.size(), 1u);
      EXPECT_EQ(o.card->table[0][0], "distance from the mark (-- cc under the 200 cc mark)");
      EXPECT_EQ(o.card->table[0][1], "-- cc");
      ASSERT_EQ(o.card->hints.size(), 1u);
      EXPECT_EQ(o.card->hints[0], "you stopped -- cc under the 200 cc mark: pour on");
      for (const auto& text : {o.card->paragraphs, o.card->notes, o.card->hints})
        for (const auto& l : text) EXPECT_EQ(l.find("187.5"), std::string::npos) << l;
    }
    if (o.screen == "locked") {
      locked = true;
      ASSERT_TRUE(o.card.has_value());
      EXPECT_EQ(o.card->headline, "No attempts left");
      ASSERT_EQ(o.card->paragraphs.size(), 1u);
      EXPECT_NE(o.card->paragraphs[0].find("1 attempt"), std::string::npos) << o.card->paragraphs[0];
      EXPECT_EQ(o.keys, "Enter or esc: menu");
    }
  }
  EXPECT_TRUE(hidden);
  EXPECT_TRUE(result);
  EXPECT_TRUE(locked);
}

TEST(InstructorSettings, TheNoAttemptsLeftCardSpeaksJapanese) {
  bool locked = false;
  for (const auto& o : play_with_settings("ja")) {
    if (o.screen != "locked") continue;
    locked = true;
    ASSERT_TRUE(o.card.has_value());
    EXPECT_EQ(o.card->headline, "挑戦回数が残っていません");
    ASSERT_EQ(o.card->paragraphs.size(), 1u);
    EXPECT_NE(o.card->paragraphs[0].find("1 回"), std::string::npos) << o.card->paragraphs[0];
    EXPECT_EQ(o.keys, "Enter または esc: メニュー");
  }
  EXPECT_TRUE(locked);
}

}  // namespace
}  // namespace pourlab::app
