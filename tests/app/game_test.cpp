// The game's screens (support_game.hpp) driven by a scripted display: the menu, a script's
// error on screen and back to the menu, restart, esc, the result screen, closing the window.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>
#include <string>
#include <vector>

#include "app/support_game.hpp"
#include "task/calibration_step.hpp"
#include "liquid/liquid.hpp"
#include "tracker/fake_isotrak.hpp"
#include "tracker/tracker.hpp"

namespace pourlab::app {
namespace {

namespace fs = std::filesystem;

// Holds the vessel where it is: the "mouse" of a display nobody touches.
class StillInput final : public task::PoseInput {
 public:
  std::string name() const override { return "mouse"; }
  task::InputSample sample(double, const geometry::Pose& current) override { return {current, true, {}, {}}; }
};

// One step of the script: when a presented overlay satisfies `when`, answer `press`.
struct Step {
  std::function<bool(const view::Overlay&)> when;
  view::Controls press;
};

bool titled(const view::Overlay& o, const std::string& text) { return o.title.find(text) != std::string::npos; }
bool banner(const view::Overlay& o) { return !o.score.empty(); }
// The screen's lines joined again (a long path is broken over lines on screen).
bool any_line(const view::Overlay& o, const std::string& text) {
  std::string all;
  for (const auto& l : o.lines) all += l;
  return all.find(text) != std::string::npos;
}

view::Controls key(bool view::Controls::*which) {
  view::Controls c;
  c.*which = true;
  return c;
}

// Answers each present() from the script; when the script is done (or after far too many
// frames) it closes the window, so a broken game cannot hang the test.
class ScriptedDisplay final : public view::Display {
 public:
  explicit ScriptedDisplay(std::vector<Step> steps) : steps_(std::move(steps)) {}
  std::string describe() const override { return "window"; }
  bool wants_frame() const override { return true; }
  view::Controls present(const liquid::World& w, const view::Overlay& o) override {
    seen.push_back(o);
    if (on_present) on_present(w);
    if (++frames > 200000 || next_ >= steps_.size()) return key(&view::Controls::quit);
    // The start card goes on at once unless a test drives it: most scripts are about play.
    if (auto_start && o.screen == "start") return key(&view::Controls::select);
    if (steps_[next_].when(o)) return steps_[next_++].press;
    return {};
  }
  void begin_scene() override { ++scenes; }
  double last_drawing_ms() const override { return 0; }
  std::unique_ptr<task::PoseInput> make_input(std::string_view) override { return std::make_unique<StillInput>(); }
  void close(const liquid::World&, const view::Overlay&) override {}
  std::shared_ptr<const render::Image> picture(const liquid::World&, const view::Overlay& o, int w, int h) override {
    pictures_asked.push_back(o.title);
    auto img = std::make_shared<render::Image>();
    img->width = w;
    img->height = h;
    img->rgba.assign(static_cast<std::size_t>(w) * h * 4, 200);
    return img;
  }

  std::vector<view::Overlay> seen;
  std::vector<std::string> pictures_asked;  // the overlay's title of each picture() call
  std::function<void(const liquid::World&)> on_present;
  long frames = 0;
  int scenes = 0;
  bool auto_start = true;
  bool script_done() const { return next_ == steps_.size(); }

 private:
  std::vector<Step> steps_;
  std::size_t next_ = 0;
};

// A folder of tasks: a short good one (0.2 s), one that does not load (error on line 3), and
// one that fails in update after 0.1 s (line 5).
struct TaskFolder {
  fs::path dir;
  TaskFolder() {
    dir = fs::temp_directory_path() / ("pourlab_game_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                      "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
    write("a_good.lua", R"(local task = { title = "Good task", brief = "Hold the cup.", time_limit = 0.2 }
function task.setup(scene)
  scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10", position = { 0, 0, 0 }, held = true }
end
function task.score(scene) return { score = 80, passed = true, breakdown = {} } end
return task
)");
    write("b_broken.lua", "local task = { title = 'Broken' }\n\nlocal x = nil + 1\nreturn task\n");
    write("c_fails_later.lua", R"(local task = { title = "Fails later", brief = "b", time_limit = 5 }
function task.setup(scene) scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10", position = { 0, 0, 0 }, held = true } end
function task.update(scene, dt)
  if scene:time() > 0.1 then
    error("the update gave up")
  end
end
function task.score(scene) return { score = 0, passed = false, breakdown = {} } end
return task
)");
  }
  ~TaskFolder() { fs::remove_all(dir); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir / name) << text; }
  GameOptions options(std::ostringstream& log) const {
    GameOptions g;
    g.tasks = tasks_in(dir);
    g.scripts_dir = fs::path(POURLAB_SOURCE_ROOT) / "scripts";
    g.log = &log;
    g.screen_frame = std::chrono::milliseconds(0);
    return g;
  }
};

// A task that runs for a minute: long enough to restart, pause or stop it by hand.
constexpr const char* kLongTask = R"(local task = { title = "Long task", brief = "b", time_limit = 60 }
function task.setup(scene) scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10", position = { 0, 0, 0 }, held = true } end
function task.score(scene) return { score = 10, passed = false, breakdown = {} } end
return task
)";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l.substr(0, l.find(' ')));
  return out;
}

TEST(Game, TheMenuListsTheTasksInOrderWithTheBrokenOneMarked) {
  TaskFolder f;
  std::ostringstream log;
  ScriptedDisplay d({{[](const view::Overlay& o) { return titled(o, "choose"); }, key(&view::Controls::back)}});
  run_game(f.options(log), d);
  ASSERT_FALSE(d.seen.empty());
  const auto& menu = d.seen.front();
  ASSERT_EQ(menu.menu.size(), 3u);
  EXPECT_EQ(menu.menu[0].title, "Good task");
  EXPECT_EQ(menu.menu[0].brief, "Hold the cup.");
  EXPECT_TRUE(menu.menu[0].chosen);
  EXPECT_NE(menu.menu[1].title.find("b_broken.lua (does not load"), std::string::npos);
  EXPECT_TRUE(menu.menu[1].broken);
  EXPECT_FALSE(menu.menu[1].chosen);
  EXPECT_EQ(menu.menu[2].title, "Fails later");
  EXPECT_TRUE(menu.menu[0].stats.empty()) << "no records, no stats";
  EXPECT_EQ(menu.screen, "menu");
  EXPECT_NE(menu.keys.find("esc: quit"), std::string::npos) << menu.keys;
  EXPECT_EQ(lines_of(log.str()), (std::vector<std::string>{"menu", "quit"}));
}

// The records are asked for the cards' stats once per showing of the menu, not per frame:
// many frames of moving the choice about, one question per exercise that loads.
TEST(Game, TheMenuAsksTheRecordsOncePerShowing) {
  TaskFolder f;
  std::ostringstream log;
  GameOptions g = f.options(log);
  int asked = 0;
  g.menu_stats = [&](const fs::path& task) {
    ++asked;
    return "best of " + task.filename().string();
  };
  int frames = 0;
  ScriptedDisplay d({{[&](const view::Overlay&) { return ++frames > 30; }, key(&view::Controls::back)}});
  run_game(g, d);
  ASSERT_GT(d.seen.size(), 30u);
  EXPECT_EQ(asked, 2);  // a_good and c_fails_later; b_broken does not load
  EXPECT_EQ(d.seen.back().menu[0].stats, "best of a_good.lua");
  EXPECT_TRUE(d.seen.back().menu[1].stats.empty());
  EXPECT_EQ(d.seen.back().menu[2].stats, "best of c_fails_later.lua");
}

// Each card's picture of its exercise's scene is drawn once, when the menu is loaded (the
// scene as set up does not change), 16:9, and goes with its card every frame; a task that
// does not load has none.
TEST(Game, TheMenuDrawsEachExercisesPictureOnceAndShowsItOnItsCard) {
  TaskFolder f;
  std::ostringstream log;
  int frames = 0;
  ScriptedDisplay d({{[&](const view::Overlay&) { return ++frames > 20; }, key(&view::Controls::back)}});
  run_game(f.options(log), d);
  EXPECT_EQ(d.pictures_asked, (std::vector<std::string>{"Good task", "Fails later"}));
  ASSERT_GT(d.seen.size(), 20u);
  for (const auto& o : {d.seen.front(), d.seen.back()}) {
    ASSERT_EQ(o.menu.size(), 3u);
    ASSERT_NE(o.menu[0].picture, nullptr);
    EXPECT_EQ(o.menu[0].picture->width * 9, o.menu[0].picture->height * 16);
    EXPECT_EQ(o.menu[1].picture, nullptr) << "a task that does not load has no picture";
    ASSERT_NE(o.menu[2].picture, nullptr);
    EXPECT_NE(o.menu[0].picture, o.menu[2].picture);
  }
  EXPECT_EQ(d.seen.front().menu[0].picture, d.seen.back().menu[0].picture) << "drawn once, not per frame";
}

TEST(Game, ABrokenTaskShowsItsErrorOnScreenAndTheGameGoesBackToTheMenu) {
  TaskFolder f;
  std::ostringstream log;
  ScriptedDisplay d({
      {[](const view::Overlay& o) { return titled(o, "choose"); }, key(&view::Controls::down)},
      {[](const view::Overlay& o) { return o.menu.size() > 1 && o.menu[1].chosen; }, key(&view::Controls::select)},
      {[](const view::Overlay& o) { return titled(o, "error"); }, key(&view::Controls::select)},
      {[](const view::Overlay& o) { return titled(o, "choose"); }, key(&view::Controls::back)},
  });
  run_game(f.options(log), d);
  EXPECT_TRUE(d.script_done());
  bool shown = false;
  for (const auto& o : d.seen)
    if (titled(o, "error") && any_line(o, "b_broken.lua:3:") && any_line(o, "arithmetic")) shown = true;
  EXPECT_TRUE(shown) << "the error screen must name the file, the line and the problem";

  EXPECT_EQ(lines_of(log.str()), (std::vector<std::string>{"menu", "error", "menu", "quit"}));
}

TEST(Game, AKeyThatMovesTheChoiceAndEnterInOneFrameSelectTheNewChoice) {
  TaskFolder f;
  std::ostringstream log;
  view::Controls down_and_enter;
  down_and_enter.down = down_and_enter.select = true;
  ScriptedDisplay d({
      {[](const view::Overlay& o) { return titled(o, "choose"); }, down_and_enter},
      {[](const view::Overlay& o) { return titled(o, "error"); }, key(&view::Controls::quit)},
  });
  run_game(f.options(log), d);
  EXPECT_TRUE(d.script_done());
  EXPECT_EQ(lines_of(log.str()), (std::vector<std::string>{"menu", "error", "quit"}));
}

TEST(Game, AnErrorDuringPlayIsAScreenThenTheMenu) {
  TaskFolder f;
  std::ostringstream log;
  ScriptedDisplay d({
      {[](const view::Overlay& o) { return titled(o, "choose"); }, key(&view::Controls::up)},
      {[](const view::Overlay& o) { return o.menu.size() > 2 && o.menu[2].chosen; }, key(&view::Controls::select)},
      {[](const view::Overlay& o) { return titled(o, "error") && any_line(o, "c_fails_later.lua:5:"); }, key(&view::Controls::back)},
      {[](const view::Overlay& o) { return titled(o, "choose"); }, key(&view::Controls::back)},
  });
  run_game(f.options(log), d);
  EXPECT_TRUE(d.script_done());
  EXPECT_EQ(lines_of(log.str()), (std::vector<std::string>{"menu", "play", "card", "go", "error", "menu", "quit"}));
}

TEST(Game, PlayToTheEndShowsTheResultThenRestartPlaysAgain) {
  TaskFolder f;
  std::ostringstream log;
  int started = 0, ended = 0;
  auto g = f.options(log);
  g.on_start = [&](task::Session&) { ++started; };
  g.on_end = [&](task::Session& s, const PlayOutcome& out) {
    ++ended;
    EXPECT_EQ(s.finish_reason(), "time");
    EXPECT_FALSE(out.quit);
    EXPECT_DOUBLE_EQ(out.score.score, 80);
  };
  ScriptedDisplay d({
      {[](const view::Overlay& o) { return titled(o, "choose"); }, key(&view::Controls::select)},
      {banner, key(&view::Controls::restart)},  // the result screen: play again
      {banner, key(&view::Controls::select)},   // the second result: back to the menu
      {[](const view::Overlay& o) { return titled(o, "choose"); }, key(&view::Controls::back)},
  });
  const auto last = run_game(g, d);
  EXPECT_TRUE(d.script_done());
  EXPECT_EQ(started, 2);
  EXPECT_EQ(ended, 2);
  ASSERT_TRUE(last.has_value());
  EXPECT_TRUE(last->score.passed);
  EXPECT_EQ(lines_of(log.str()), (std::vector<std::string>{"menu", "play", "card", "go", "result", "play", "card", "go", "result", "menu", "quit"}));
  for (const auto& o : d.seen) {
    if (banner(o)) {
      EXPECT_EQ(o.score, "80 / 100 passed");
    }
  }
}

TEST(Game, RestartDuringPlayAbandonsTheAttemptAndEscStopsIt) {
  TaskFolder f;
  f.write("a_good.lua", kLongTask);
  std::ostringstream log;
  int ended = 0;
  auto g = f.options(log);
  g.on_end = [&](task::Session& s, const PlayOutcome& out) {
    ++ended;
    EXPECT_EQ(s.finish_reason(), "quit");
    EXPECT_TRUE(out.quit);
  };
  ScriptedDisplay d({
      {[](const view::Overlay& o) { return titled(o, "choose"); }, key(&view::Controls::select)},
      {[](const view::Overlay& o) { return titled(o, "Long task"); }, key(&view::Controls::restart)},
      {[](const view::Overlay& o) { return titled(o, "Long task"); }, key(&view::Controls::back)},
      // esc stopped it: its result shows (scored, and said to be stopped), Enter goes on.
      {[](const view::Overlay& o) { return o.screen == "result"; }, key(&view::Controls::select)},
      {[](const view::Overlay& o) { return titled(o, "choose"); }, key(&view::Controls::quit)},
  });
  run_game(g, d);
  EXPECT_TRUE(d.script_done());
  EXPECT_EQ(ended, 2);  // the restarted attempt is an attempt of its own (abandoned), with no result screen
  bool result_shown = false;
  for (const auto& o : d.seen) {
    if (o.screen != "result") continue;
    result_shown = true;
    ASSERT_TRUE(o.card.has_value());
    EXPECT_EQ(o.card->headline, "Not passed");
    EXPECT_EQ(o.card->headline_note, "10 / 100");
    ASSERT_FALSE(o.card->paragraphs.empty());
    EXPECT_NE(o.card->paragraphs[0].find("You stopped at"), std::string::npos) << o.card->paragraphs[0];
    EXPECT_NE(o.card->paragraphs[0].find("abandoned"), std::string::npos) << o.card->paragraphs[0];
    EXPECT_NE(o.keys.find("esc: menu"), std::string::npos) << o.keys;
  }
  EXPECT_TRUE(result_shown) << "esc during play must show the result, not skip it";
  EXPECT_EQ(lines_of(log.str()), (std::vector<std::string>{"menu", "play", "card", "go", "restart", "play", "card", "go", "result", "menu", "quit"}));
}

// A course's menu: the entries' stats, ticks and locks on the menu's cards; Enter on a locked
// exercise shows the card saying why (no session is made), esc goes back; the open one plays,
// and the course is asked again when the menu comes back (an attempt may have passed a step).
TEST(Game, ACourseMenuTicksLocksAndRefusesToStartALockedExercise) {
  TaskFolder f;
  std::ostringstream log;
  auto g = f.options(log);
  g.tasks = {f.dir / "a_good.lua", f.dir / "c_fails_later.lua"};
  int asked = 0;
  g.course = [&] {
    ++asked;
    std::vector<CourseMenuEntry> e(2);
    e[0].task = g.tasks[0];
    e[0].stats = "best 80 / 100 in 1 attempt, passed";
    e[0].passed = true;
    e[1].task = g.tasks[1];
    e[1].stats = "locked: pass a_good first";
    e[1].locked = true;
    e[1].locked_why = "Pass a_good with 70 or more first.";
    return e;
  };
  int started = 0;
  g.on_start = [&](task::Session&) { ++started; };
  ScriptedDisplay d({
      {[](const view::Overlay& o) { return titled(o, "choose"); }, key(&view::Controls::down)},
      {[](const view::Overlay& o) { return o.menu.size() == 2 && o.menu[1].chosen; }, key(&view::Controls::select)},
      {[](const view::Overlay& o) { return o.screen == "locked"; }, key(&view::Controls::back)},
      {[](const view::Overlay& o) { return titled(o, "choose"); }, key(&view::Controls::up)},
      {[](const view::Overlay& o) { return o.menu.size() == 2 && o.menu[0].chosen; }, key(&view::Controls::select)},
      {banner, key(&view::Controls::select)},
      {[](const view::Overlay& o) { return titled(o, "choose"); }, key(&view::Controls::back)},
  });
  run_game(g, d);
  EXPECT_TRUE(d.script_done());
  const auto& menu = d.seen.front().menu;
  ASSERT_EQ(menu.size(), 2u);
  EXPECT_TRUE(menu[0].passed);
  EXPECT_FALSE(menu[0].locked);
  EXPECT_EQ(menu[0].stats, "best 80 / 100 in 1 attempt, passed");
  EXPECT_TRUE(menu[1].locked);
  EXPECT_EQ(menu[1].stats, "locked: pass a_good first");
  bool card_shown = false;
  for (const auto& o : d.seen) {
    if (o.screen != "locked") continue;
    card_shown = true;
    ASSERT_TRUE(o.card.has_value());
    EXPECT_EQ(o.card->headline, "Locked");
    EXPECT_EQ(o.card->kicker, "Fails later");
    EXPECT_EQ(o.card->paragraphs, (std::vector<std::string>{"Pass a_good with 70 or more first."}));
    EXPECT_EQ(o.keys, "Enter or esc: menu");
  }
  EXPECT_TRUE(card_shown);
  EXPECT_EQ(started, 1) << "the locked exercise must not start";
  EXPECT_EQ(asked, 2) << "the course is asked each time the menu comes back from an exercise";
  EXPECT_EQ(lines_of(log.str()),
            (std::vector<std::string>{"menu", "locked", "menu", "play", "card", "go", "result", "menu", "quit"}));
}

// A pause is part of the session: on_pause hears its wall-clock length when it ends, and the
// frames counted are the frames of play, not the paused ones.
TEST(Game, APauseIsReportedWithItsLengthAndItsFramesAreNotCounted) {
  TaskFolder f;
  f.write("a_good.lua", kLongTask);
  std::ostringstream log;
  auto g = f.options(log);
  std::vector<double> pauses;
  long frames = -1;
  g.on_pause = [&](task::Session& s, double seconds) {
    pauses.push_back(seconds);
    EXPECT_GT(s.time(), 0.0);
  };
  g.on_end = [&](task::Session&, const PlayOutcome& out) { frames = out.frames; };
  auto since = std::make_shared<std::optional<std::chrono::steady_clock::time_point>>();
  ScriptedDisplay d({
      {[](const view::Overlay& o) { return titled(o, "choose"); }, key(&view::Controls::select)},
      {[](const view::Overlay& o) { return o.screen == "play" && o.time > 0.05; }, key(&view::Controls::pause_toggled)},
      {[since](const view::Overlay& o) {  // paused for 150 ms of wall clock
         if (!o.paused) return false;
         if (!*since) *since = std::chrono::steady_clock::now();
         return std::chrono::steady_clock::now() - **since > std::chrono::milliseconds(150);
       },
       key(&view::Controls::pause_toggled)},
      {[](const view::Overlay& o) { return o.screen == "play" && !o.paused && o.time > 0.2; }, key(&view::Controls::pause_toggled)},
      {[](const view::Overlay& o) { return o.paused; }, key(&view::Controls::back)},  // esc while paused
      {[](const view::Overlay& o) { return o.screen == "result"; }, key(&view::Controls::select)},
      {[](const view::Overlay& o) { return titled(o, "choose"); }, key(&view::Controls::back)},
  });
  run_game(g, d);
  EXPECT_TRUE(d.script_done());
  ASSERT_EQ(pauses.size(), 2u) << "the second pause ends with the session";
  EXPECT_GE(pauses[0], 0.15);
  EXPECT_LT(pauses[0], 5.0);
  long play = 0, paused = 0;
  for (const auto& o : d.seen) {
    if (o.screen != "play") continue;
    (o.paused ? paused : play) += 1;
  }
  EXPECT_GT(paused, 2);
  EXPECT_EQ(frames, play) << "frames counted exclude the paused ones (" << paused << " paused)";
}

TEST(Game, WithoutAMenuTheResultLeavesTheGame) {
  TaskFolder f;
  std::ostringstream log;
  GameOptions g;
  g.tasks = {f.dir / "a_good.lua"};
  g.menu = false;
  g.first = 0;
  g.scripts_dir = fs::path(POURLAB_SOURCE_ROOT) / "scripts";
  g.log = &log;
  g.screen_frame = std::chrono::milliseconds(0);
  ScriptedDisplay d({{banner, key(&view::Controls::select)}});
  const auto last = run_game(g, d);
  EXPECT_TRUE(d.script_done());
  ASSERT_TRUE(last.has_value());
  EXPECT_EQ(lines_of(log.str()), (std::vector<std::string>{"play", "card", "go", "result", "quit"}));
}

TEST(Game, ASaveDuringPlayReloadsWithoutTheCardAndABrokenSaveWaitsOnItsErrorScreen) {
  TaskFolder f;
  std::ostringstream log;
  GameOptions g = f.options(log);
  g.tasks = {f.dir / "a_good.lua"};
  g.menu = false;
  g.first = 0;
  const std::string good = [&] {
    std::ifstream in(g.tasks[0]);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  }();
  // The author's saves, as --watch's inotify would report them: at the 3rd poll a broken
  // file, at the 6th the good one again.
  int polls = 0;
  g.saved = [&](const std::filesystem::path& playing) {
    EXPECT_EQ(playing, g.tasks[0]);
    ++polls;
    if (polls == 3) f.write("a_good.lua", "local task = {\n  title = \n");
    if (polls == 6) f.write("a_good.lua", good);
    return polls == 3 || polls == 6;
  };
  ScriptedDisplay d({{[](const view::Overlay& o) { return titled(o, "error") && any_line(o, "a_good.lua:3:"); }, {}},
                     {banner, key(&view::Controls::select)}});
  run_game(g, d);
  EXPECT_TRUE(d.script_done());
  EXPECT_EQ(lines_of(log.str()),
            (std::vector<std::string>{"play", "card", "go", "reload", "play", "error", "reload", "play", "go", "result", "quit"}));
}

TEST(Game, ClosingTheWindowLeavesFromPlay) {
  TaskFolder f;
  std::ostringstream log;
  ScriptedDisplay d({
      {[](const view::Overlay& o) { return titled(o, "choose"); }, key(&view::Controls::select)},
      {[](const view::Overlay& o) { return titled(o, "Good task"); }, key(&view::Controls::quit)},
  });
  run_game(f.options(log), d);
  EXPECT_TRUE(d.script_done());
  EXPECT_EQ(lines_of(log.str()), (std::vector<std::string>{"menu", "play", "card", "go", "result", "quit"}));
}

}  // namespace
}  // namespace pourlab::app

namespace pourlab::app {
namespace {

// The game without a menu on a_good.lua of `f`, with the device simulator as tracker:PORT
// and the calibration file in the folder.
GameOptions tracker_game(const TaskFolder& f, const tracker::FakeIsotrak& device, std::ostringstream& log) {
  GameOptions g;
  g.tasks = {f.dir / "a_good.lua"};
  g.menu = false;
  g.first = 0;
  g.input = "tracker:" + device.path();
  g.scripts_dir = fs::path(POURLAB_SOURCE_ROOT) / "scripts";
  g.calibration_path = (f.dir / "calibration.json").string();
  g.log = &log;
  g.screen_frame = std::chrono::milliseconds(2);
  return g;
}

// The in-game calibration against the device simulator on a pseudo terminal: c during play,
// the cup held level, then on mark A, then on mark B, each confirmed with Enter; the file is
// saved and the input uses it at once (the held vessel at mark B's scene position).
TEST(Game, TheTrackerIsCalibratedInGame) {
  TaskFolder f;
  f.write("a_good.lua", R"(local task = { title = "Held", brief = "b", time_limit = 120 }
function task.setup(scene) scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10", position = { 0, 12, 0 }, held = true } end
function task.score(scene) return { score = 10, passed = false, breakdown = {} } end
return task
)");
  tracker::FakeIsotrakConfig dc;
  dc.rate_hz = 120;
  tracker::FakeIsotrak device(dc);
  // Level: the receiver's attitude with the cup upright; marks 8 cm apart along the
  // tracker's y (scene x), so the gain is the scene marks' 20 cm / 8 cm = 2.5.
  const tracker::DevicePose level{{30, 0, -5}, {10, 0, 0}}, at_a{{30, -4, -5}, {10, 0, 0}},
      at_b{{30, 4, -5}, {10, 0, 0}};
  device.hold(level);
  std::ostringstream log;
  GameOptions g = tracker_game(f, device, log);
  // Each step: put the cup where it should be, let a few records pass, then Enter.
  auto put = [&](const std::string& step, const tracker::DevicePose& pose) {
    auto since = std::make_shared<std::optional<std::chrono::steady_clock::time_point>>();
    return Step{[&device, step, pose, since](const view::Overlay& o) {
                  if (o.instruction.rfind(step, 0) != 0 || o.instruction.find("measuring") != std::string::npos) return false;
                  if (!*since) {
                    device.hold(pose);
                    *since = std::chrono::steady_clock::now();
                  }
                  return std::chrono::steady_clock::now() - **since > std::chrono::milliseconds(200);
                },
                key(&view::Controls::select)};
  };
  geometry::Pose held_at_end;
  bool seen_playing_after = false;
  ScriptedDisplay d({
      {[](const view::Overlay& o) { return titled(o, "Held") && o.input_message.empty(); }, key(&view::Controls::calibrate)},
      put("1/3", level),
      put("2/3", at_a),
      put("3/3", at_b),
      {[&](const view::Overlay& o) {
         if (!titled(o, "Held")) return false;
         seen_playing_after = true;
         return o.time > 0.5;  // the session runs again, with the new calibration
       },
       key(&view::Controls::back)},
  });
  d.on_present = [&](const liquid::World& w) { held_at_end = w.vessel(w.vessel_id(0)).pose; };
  run_game(g, d);
  ASSERT_TRUE(d.script_done()) << log.str();
  EXPECT_TRUE(seen_playing_after);
  EXPECT_NE(log.str().find("calibrated " + g.calibration_path), std::string::npos) << log.str();
  const tracker::Calibration c = tracker::load_calibration(g.calibration_path);
  EXPECT_NEAR(c.gain, 20.0 / 8.0, 1e-6);
  EXPECT_NEAR(c.yaw, 0.0, 1e-6);
  // Held at mark B: the vessel is at the scene's mark B, upright.
  EXPECT_NEAR(held_at_end.position.x(), 10, 0.05);
  EXPECT_NEAR(held_at_end.position.y(), 12, 0.05);
  EXPECT_NEAR(held_at_end.position.z(), 0, 0.05);
  EXPECT_NEAR(held_at_end.orientation.phi, 0, 1e-3);
}

// The long task played with the device simulator at 120 records/s, held still.
struct LongTrackerGame {
  TaskFolder f;
  tracker::FakeIsotrak device{config()};
  std::ostringstream log;
  GameOptions g;
  LongTrackerGame() {
    f.write("a_good.lua", kLongTask);
    device.hold({{30, 0, -5}, {10, 0, 0}});
    g = tracker_game(f, device, log);
  }
  static tracker::FakeIsotrakConfig config() {
    tracker::FakeIsotrakConfig dc;
    dc.rate_hz = 120;
    return dc;
  }
};

// A session with a live tracker hands each frame that stepped its pose's age at the swap
// (the replay's "age" lines, docs/replay-format.md): one a frame that stepped, none of a
// paused one, each the input's latency and a little more, not an age since the start.
TEST(Game, ATrackerSessionReportsEachFramesPoseAge) {
  LongTrackerGame t;
  auto& log = t.log;
  auto& g = t.g;
  std::vector<double> ages;
  g.on_pose_age = [&](task::Session&, double ms) { ages.push_back(ms); };
  long paused_frames = 0;
  ScriptedDisplay d({
      {[](const view::Overlay& o) { return titled(o, "Long task") && o.time > 0.3; }, key(&view::Controls::pause_toggled)},
      {[&](const view::Overlay& o) { return o.paused && ++paused_frames > 20; }, key(&view::Controls::pause_toggled)},
      {[](const view::Overlay& o) { return !o.paused && o.time > 0.6; }, key(&view::Controls::back)},
  });
  run_game(g, d);
  ASSERT_TRUE(d.script_done()) << log.str();
  // Frames come faster than steps here (nothing is drawn): a frame stepped when its time
  // moved on.
  long stepped = 0, paused = 0;
  double last_time = 0;
  for (const auto& o : d.seen) {
    if (o.screen != "play") continue;
    if (o.paused) ++paused;
    if (o.time > last_time) ++stepped;
    last_time = o.time;
  }
  ASSERT_GT(paused, 20);
  EXPECT_EQ(static_cast<long>(ages.size()), stepped);
  ASSERT_GT(ages.size(), 10u) << log.str();
  for (double ms : ages) {
    EXPECT_GE(ms, 0);
    EXPECT_LT(ms, 250);  // a record is taken within a frame or two of its arrival
  }
}

// A tracker that dies mid-attempt is a banner and the attempt waits; tab hands the vessel
// to the mouse, which goes on from where it is, and the attempt runs on (issue 20: "a device
// that vanishes mid-session is shown on screen and the session can go on with the mouse").
TEST(Game, TheMouseGoesOnWhenTheTrackerIsLost) {
  LongTrackerGame t;
  auto& device = t.device;
  auto& log = t.log;
  auto& g = t.g;
  double lost_at = -1;
  std::string keys_when_lost, keys_after;
  ScriptedDisplay d({
      {[&](const view::Overlay& o) {
         if (titled(o, "Long task") && o.time > 0.2) device.set_dead(true);
         return !o.input_message.empty();
       },
       {}},
      {[&](const view::Overlay& o) {
         lost_at = o.time;
         keys_when_lost = o.keys;
         return true;
       },
       key(&view::Controls::use_mouse)},
      {[&](const view::Overlay& o) {
         keys_after = o.keys;
         return o.input_message.empty() && o.time > lost_at + 0.3;  // the attempt runs on
       },
       key(&view::Controls::back)},
  });
  run_game(g, d);
  ASSERT_TRUE(d.script_done()) << log.str();
  EXPECT_NE(keys_when_lost.find("tab: go on with the mouse"), std::string::npos) << keys_when_lost;
  EXPECT_NE(log.str().find("mouse: takes over from the lost tracker"), std::string::npos) << log.str();
  EXPECT_NE(keys_after.find("esc: stop"), std::string::npos) << keys_after;
  EXPECT_EQ(keys_after.find("calibrate"), std::string::npos) << "the mouse is not calibrated: " << keys_after;
  EXPECT_EQ(keys_after.find("tab:"), std::string::npos) << keys_after;
}

}  // namespace
}  // namespace pourlab::app

namespace pourlab::task {
namespace {

// Marks at one spot cannot give a heading or a gain: the step fails with the reason, and
// Enter starts it again from the first step.
TEST(CalibrationStep, MarksAtOneSpotFailWithTheReasonAndEnterStartsAgain) {
  tracker::FakeIsotrakConfig dc;
  dc.rate_hz = 200;
  tracker::FakeIsotrak device(dc);
  device.hold({{30, 0, -5}, {0, 0, 0}});
  tracker::TrackerConfig tc;
  tc.port = device.path();
  tracker::Tracker link(tc);
  CalibrationStep step(link, {});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  auto run_until = [&](auto done) {
    while (!done() && std::chrono::steady_clock::now() < deadline) {
      step.update();
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return done();
  };
  ASSERT_TRUE(run_until([&] { return step.readout().rfind("receiver at 30.0, 0.0, -5.0", 0) == 0; })) << step.readout();
  EXPECT_EQ(step.prompt().rfind("1/3: hold the cup level", 0), 0u);
  for (auto next : {CalibrationStep::Phase::mark_a, CalibrationStep::Phase::mark_b, CalibrationStep::Phase::failed}) {
    step.confirm();
    EXPECT_TRUE(step.measuring());
    ASSERT_TRUE(run_until([&] { return step.phase() == next; })) << step.prompt();
  }
  EXPECT_NE(step.error().find("0.00 cm apart"), std::string::npos) << step.error();
  EXPECT_NE(step.prompt().find("press Enter to start again"), std::string::npos);
  step.confirm();
  EXPECT_EQ(step.phase(), CalibrationStep::Phase::level);
  EXPECT_FALSE(step.measuring());
}

}  // namespace
}  // namespace pourlab::task
