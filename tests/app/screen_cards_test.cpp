// The cards of the game's screens (app/screen_cards.hpp): the start card, the result's
// table, pass rule and hints, the generic hint for an item that lost points, the trainee's
// history from the records, and the task table's optional pass_rule.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/screen_cards.hpp"
#include "temp_task.hpp"
#include "app/screen_sign_in.hpp"
#include "core/errors.hpp"
#include "records/attempt.hpp"
#include "records/records_store.hpp"
#include "script/script_error.hpp"
#include "liquid/liquid.hpp"
#include "task/session.hpp"

namespace pourlab::app {
namespace {

namespace fs = std::filesystem;

// A task file for this test.
struct TempTask : testing::TempTask {
  explicit TempTask(const std::string& text) : testing::TempTask("pourlab_cards_", text) {}
};

const char* kTask = R"(local task = { title = "Fill it", brief = "Pour to the mark.", time_limit = 5,
  pass_rule = "End within 10 cc of the mark." }
function task.setup(scene) scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10", position = { 0, 0, 0 }, held = true } end
function task.score(scene) return { score = 55, passed = false, breakdown = {} } end
return task
)";

task::BreakdownItem item(const std::string& what, double value, const std::string& unit, double points, double max,
                         const std::string& note = "", const std::string& hint = "") {
  task::BreakdownItem it;
  it.what = what;
  it.value = value;
  it.unit = unit;
  it.points = points;
  it.max = max;
  it.note = note;
  it.hint = hint;
  return it;
}

TEST(ScreenCards, TheStartCardSaysWhatToDoThePassRuleAndTheControlsOfTheInput) {
  TempTask t(kTask);
  task::Session s(t.options());
  const render::Card c = start_card(s, "mouse");
  EXPECT_EQ(c.headline, "Fill it");
  EXPECT_EQ(c.headline_note, "5 s");
  ASSERT_EQ(c.paragraphs.size(), 2u);
  EXPECT_EQ(c.paragraphs[0], "Pour to the mark.");
  EXPECT_EQ(c.paragraphs[1], "To pass: End within 10 cc of the mark.");
  EXPECT_EQ(c.hints_title, "Controls (mouse)");
  ASSERT_FALSE(c.hints.empty());
  EXPECT_EQ(c.hints[0].rfind("left-drag: move the cup", 0), 0u) << c.hints[0];
  // Another input, other controls.
  const render::Card g = start_card(s, "gamepad");
  EXPECT_EQ(g.hints[0].rfind("left stick: move the cup", 0), 0u) << g.hints[0];
}

TEST(ScreenCards, ATaskWithoutAPassRuleShowsNoneAndABadOneIsAnErrorNamingTheFile) {
  TempTask none(R"(local task = { title = "T", brief = "b", time_limit = 1 }
function task.setup(scene) end
function task.score(scene) return { score = 0, passed = false, breakdown = {} } end
return task
)");
  task::Session s(none.options());
  EXPECT_EQ(s.pass_rule(), "");
  EXPECT_EQ(start_card(s, "demo").paragraphs.size(), 1u);

  TempTask bad(R"(local task = { title = "T", brief = "b", time_limit = 1, pass_rule = 42 }
function task.setup(scene) end
function task.score(scene) return { score = 0, passed = false, breakdown = {} } end
return task
)");
  try {
    task::Session b(bad.options());
    FAIL() << "a pass_rule that is not a string must be refused";
  } catch (const script::ScriptError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(bad.file.filename().string()), std::string::npos) << m;
    EXPECT_NE(m.find("'pass_rule'"), std::string::npos) << m;
  }
}

TEST(ScreenCards, TheResultIsATableWithAHintPerItemThatLostPoints) {
  TempTask t(kTask);
  task::Session s(t.options());
  PlayOutcome out;
  out.score.score = 55;
  out.score.passed = false;
  out.score.breakdown = {item("distance from the mark", 12, "cc", 13, 20, "12 cc over the 200 cc mark"),
                         item("slowing near the mark", 91.2, "cc/s", 2, 15, "", "slow down earlier"),
                         item("spilled", 0, "cc", 40, 40)};
  s.end("time");
  const render::Card c = result_card(s, out, nullptr);
  EXPECT_EQ(c.headline, "Not passed");
  EXPECT_EQ(c.tone, render::Tone::bad);
  EXPECT_EQ(c.headline_note, "55 / 100");
  EXPECT_EQ(c.paragraphs.at(1), "To pass: End within 10 cc of the mark.");
  ASSERT_EQ(c.table.size(), 3u);
  EXPECT_EQ(c.table[0], (std::vector<std::string>{"distance from the mark (12 cc over the 200 cc mark)", "12 cc", "13 / 20"}));
  EXPECT_EQ(c.table[1][1], "91.2 cc/s");
  EXPECT_EQ(c.table[2][1], "0 cc") << "a whole number reads whole";
  EXPECT_EQ(c.table_lost, (std::vector<bool>{true, true, false}));
  // The task's own hint where it gave one, the generic one where it did not; none for the
  // item that kept its points.
  EXPECT_EQ(c.hints, (std::vector<std::string>{"12 cc over the 200 cc mark: lost 7 of 20", "slow down earlier"}));
  EXPECT_EQ(c.hints_title, "How to do better");
  EXPECT_TRUE(c.notes.empty()) << "no records: no history line";
}

TEST(ScreenCards, TheGenericHintNamesWhatWasMeasuredWithoutANote) {
  EXPECT_EQ(lost_points_hint(item("spilled", 14.5, "cc", 25.5, 40)), "spilled 14.5 cc: lost 14.5 of 40");
  EXPECT_EQ(lost_points_hint(item("spilled", 0, "cc", 40, 40)), "") << "nothing lost, nothing to say";
  task::BreakdownItem no_points;
  no_points.what = "tilt";
  no_points.value = 3;
  EXPECT_EQ(lost_points_hint(no_points), "") << "an item without points has none to lose";
}

TEST(ScreenCards, AStoppedAttemptSaysSoAndAPassIsGreen) {
  TempTask t(kTask);
  task::Session s(t.options());
  s.run_steps(12);
  s.end("quit");
  PlayOutcome out;
  out.quit = true;
  out.score.score = 100;
  out.score.passed = true;
  const render::Card c = result_card(s, out, nullptr);
  EXPECT_EQ(c.headline, "Passed");
  EXPECT_EQ(c.tone, render::Tone::good);
  EXPECT_EQ(c.paragraphs.at(0), "You stopped at 0.1 s of 5 s: scored as it stood, and kept as an abandoned attempt.");
}

TEST(ScreenCards, WithRecordsTheResultShowsThePourCurveAndThePreviousBest) {
  const fs::path db = fs::temp_directory_path() / "pourlab_cards_history.sqlite";
  fs::remove(db);
  {
    auto store = records::RecordsStore::open_for_writing(db);
    auto attempt = [](const std::string& id, const std::string& trainee, double score) {
      records::Attempt a;
      a.id = id;
      a.trainee = trainee;
      a.task = "scripts/tasks/pour_to_mark.lua";
      a.task_title = "Pour to the mark";
      a.started = "2026-12-18T10:00:00.000Z";
      a.score = score;
      a.outcome = records::kFinished;
      return a;
    };
    store.add(attempt("00000000-0000-4000-8000-000000000001", "Zoë", 62));
    store.add(attempt("00000000-0000-4000-8000-000000000002", "Zoë", 81.5));
    store.add(attempt("00000000-0000-4000-8000-000000000003", "Ann", 99));  // another trainee
    records::Attempt now = attempt("00000000-0000-4000-8000-000000000004", "Zoë", 70);
    now.curve = {{"t", {0.0, 0.1, 0.2}},
                 {"held", "cup"},
                 {"vessels", {{"beaker", {{"water", {0.0, 50.0, 120.0}}, {"oil", {0.0, 1.0, 2.0}}}}, {"cup", {{"water", {300.0, 250.0, 180.0}}}}}},
                 {"marks", {{{"vessel", "beaker"}, {"volume_cc", 200.0}, {"label", "200 cc"}}}}};
    store.add(now);
    const AttemptHistory h = attempt_history(store, now);
    EXPECT_EQ(h.previous_attempts, 2);
    ASSERT_TRUE(h.previous_best.has_value());
    EXPECT_DOUBLE_EQ(*h.previous_best, 81.5);
    ASSERT_TRUE(h.curve.has_value());
    EXPECT_EQ(h.curve->value, (std::vector<double>{0.0, 51.0, 122.0})) << "the marked vessel, all kinds";
    EXPECT_DOUBLE_EQ(h.curve->mark, 200.0);
    // The menu's line for the trainee on that exercise (by its file name), this attempt included.
    EXPECT_EQ(menu_stats(store, "Zoë", "/elsewhere/pour_to_mark.lua"), "best 81.5 / 100 in 3 attempts");
    EXPECT_EQ(menu_stats(store, "Bob", "/elsewhere/pour_to_mark.lua"), "not tried yet");

    TempTask t(kTask);
    task::Session s(t.options());
    s.end("time");
    PlayOutcome out;
    const render::Card c = result_card(s, out, &h);
    ASSERT_TRUE(c.plot.has_value());
    EXPECT_EQ(c.notes.back(), "Your best before: 81.5 / 100 over 2 attempts.");
  }
  fs::remove(db);
  fs::remove(fs::path(db.string() + "-wal"));
  fs::remove(fs::path(db.string() + "-shm"));
}

// Answers each present() with the next of its controls; closes the window when they run out.
class KeysDisplay final : public view::Display {
 public:
  explicit KeysDisplay(std::vector<view::Controls> keys) : keys_(std::move(keys)) {}
  std::string describe() const override { return "window"; }
  bool wants_frame() const override { return true; }
  view::Controls present(const liquid::World&, const view::Overlay& o) override {
    seen.push_back(o);
    if (next_ >= keys_.size()) {
      view::Controls quit;
      quit.quit = true;
      return quit;
    }
    return keys_[next_++];
  }
  void begin_scene() override {}
  double last_drawing_ms() const override { return 0; }
  std::unique_ptr<task::PoseInput> make_input(std::string_view) override { return nullptr; }
  void close(const liquid::World&, const view::Overlay&) override {}
  std::vector<view::Overlay> seen;

 private:
  std::vector<view::Controls> keys_;
  std::size_t next_ = 0;
};

view::Controls typed(const std::string& text, int erase = 0) {
  view::Controls c;
  c.text = text;
  c.erase = erase;
  return c;
}

TEST(SignIn, ATypedNameWithBackspacesIsTheTraineeAndABlankOneIsRefusedOnScreen) {
  view::Controls enter;
  enter.select = true;
  // Enter on nothing, two spaces and Enter (both refused: blank), the spaces erased, "Zoz",
  // one backspace, an e with diaeresis, Enter.
  KeysDisplay d({enter, typed("  "), enter, typed("", 2), typed("Zoz"), typed("", 1), typed("\xC3\xAB"), enter});
  const auto name = sign_in_screen(d, {"Ann", "Bob"}, std::chrono::milliseconds(0));
  ASSERT_TRUE(name.has_value());
  EXPECT_EQ(*name, "Zo\xC3\xAB") << "Zoz, one backspace, then an e with diaeresis";
  bool refused = false;
  for (const auto& o : d.seen) {
    ASSERT_EQ(o.menu.size(), 3u) << "the new name, then the records' trainees";
    EXPECT_EQ(o.menu[1].title, "Ann");
    if (o.menu[0].broken) refused = true;
  }
  EXPECT_TRUE(refused) << "a blank name is refused with its problem on screen";
}

TEST(SignIn, UpAndEnterPickAKnownTraineeAndEscLeaves) {
  view::Controls up, enter, esc;
  up.up = true;
  enter.select = true;
  esc.back = true;
  KeysDisplay pick({up, enter});
  EXPECT_EQ(sign_in_screen(pick, {"Ann", "Bob"}, std::chrono::milliseconds(0)), std::optional<std::string>("Bob"));
  KeysDisplay leave({esc});
  EXPECT_FALSE(sign_in_screen(leave, {"Ann"}, std::chrono::milliseconds(0)).has_value());
  EXPECT_EQ(erase_characters("a\xC3\xAB\xE2\x82\xAC", 2), "a") << "code points, not bytes";
}

}  // namespace
}  // namespace pourlab::app
