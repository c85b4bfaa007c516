// The five exercises pass with their own demos, keep every drop accounted for, and their
// breakdowns report measured quantities.
#include <gtest/gtest.h>

#include "task/input_still.hpp"
#include "task/session.hpp"
#include "task_test_support.hpp"

namespace pourlab::task {
namespace {

class Exercise : public ::testing::TestWithParam<const char*> {};

TEST_P(Exercise, DemoPassesAndLedgerBalances) {
  SessionOptions o;
  o.task = testing::scripts_dir() / "tasks" / (std::string(GetParam()) + ".lua");
  o.scripts_dir = testing::scripts_dir();
  Session s(o);
  ASSERT_TRUE(s.has_demo());
  s.set_input(s.demo_input());
  while (!s.finished()) s.run_steps(2);
  // The time limit, or the task itself (the titration ends when done is pressed).
  EXPECT_TRUE(s.finish_reason() == "time" || s.finish_reason() == "task") << s.finish_reason();
  const TaskScore score = s.score();
  std::string lines;
  for (const auto& l : breakdown_lines(score.breakdown)) lines += l + "\n";
  EXPECT_TRUE(score.passed) << GetParam() << " scored " << score.score << "\n" << lines;
  EXPECT_GE(score.score, 0);
  EXPECT_LE(score.score, 100);
  ASSERT_FALSE(score.breakdown.empty());
  for (const auto& item : score.breakdown) {
    EXPECT_FALSE(item.what.empty());
    EXPECT_TRUE(item.value.has_value()) << item.what;
    EXPECT_FALSE(item.unit.empty()) << item.what;
    EXPECT_FALSE(item.note.empty()) << item.what;
  }
  EXPECT_EQ(s.world().ledger().total.error(), 0);
}

// Doing nothing must not look like doing the task (issue 16): the idle trainee (--input
// still) scores 10 or less, and every item that lost points says how to earn them.
TEST_P(Exercise, AnIdleTraineeScoresTenOrLessAndGetsHints) {
  SessionOptions o;
  o.task = testing::scripts_dir() / "tasks" / (std::string(GetParam()) + ".lua");
  o.scripts_dir = testing::scripts_dir();
  Session s(o);
  s.set_input(std::make_unique<StillInput>());
  while (!s.finished()) s.run_steps(2);
  EXPECT_EQ(s.finish_reason(), "time");
  const TaskScore score = s.score();
  EXPECT_LE(score.score, 10) << GetParam();
  EXPECT_FALSE(score.passed);
  for (const auto& item : score.breakdown) {
    if (item.points && item.max && *item.points < *item.max) {
      EXPECT_FALSE(item.hint.empty()) << GetParam() << ": " << item.what;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Tasks, Exercise,
                         ::testing::Values("catch", "pour_to_mark", "skim", "share_stock", "dilution", "titration",
                                           "fill_line", "carry_soup", "ladle_soup"));

// The bubble level is drawn only where the task asks for it (its `bubble_level`): the
// exercises whose skill is keeping the vessel level, not the pours (the trainee tilts on
// purpose there).
TEST(Exercise, OnlyCatchAndCarrySoupAskForTheBubbleLevel) {
  for (const char* name : {"catch", "pour_to_mark", "skim", "share_stock", "dilution", "titration", "fill_line",
                           "carry_soup", "ladle_soup"}) {
    SessionOptions o;
    o.task = testing::scripts_dir() / "tasks" / (std::string(name) + ".lua");
    o.scripts_dir = testing::scripts_dir();
    Session s(o);
    const std::string n = name;
    EXPECT_EQ(s.bubble_level(), n == "catch" || n == "carry_soup") << name;
  }
}

// A demo that does nothing fails catch: the scoring measures the pour, not attendance.
TEST(Exercise, CatchFailsWithAStillCup) {
  SessionOptions o;
  o.task = testing::scripts_dir() / "tasks" / "catch.lua";
  o.scripts_dir = testing::scripts_dir();
  Session s(o);  // no input: the cup stays under the left tap only
  while (!s.finished()) s.run_steps(2);
  const TaskScore score = s.score();
  EXPECT_FALSE(score.passed);
  EXPECT_LT(score.score, 90);
}

// Which tap runs next, from catch's schedules (left 1.0-3.0 and 8.4-10.8 s, right 4.6-7.0 s):
// what the HUD cues. While a tap runs, the next is the other one.
TEST(Exercise, CatchSaysWhichTapRunsNext) {
  SessionOptions o;
  o.task = testing::scripts_dir() / "tasks" / "catch.lua";
  o.scripts_dir = testing::scripts_dir();
  Session s(o);
  const auto at_start = s.next_tap();
  EXPECT_EQ(at_start.tap, 0);  // the left tap, first made
  EXPECT_NEAR(at_start.in, 1.0, 1e-9);
  while (s.time() < 2.0 - 1e-9) s.run_steps(2);  // the left one is running
  const auto running_left = s.next_tap();
  EXPECT_EQ(running_left.tap, 1);
  EXPECT_NEAR(running_left.in, 2.6, 1e-6);
  while (s.time() < 5.0 - 1e-9) s.run_steps(2);
  EXPECT_EQ(s.next_tap().tap, 0);
  EXPECT_NEAR(s.next_tap().in, 3.4, 1e-6);
  while (s.time() < 9.0 - 1e-9) s.run_steps(2);
  EXPECT_EQ(s.next_tap().tap, -1) << "the last pour has started: nothing to cue";
}

TEST(NextTap, TheSoonestStartAfterNowFirstOnATie) {
  std::vector<script::TapSchedule> s(3);
  s[0].intervals = {{1, 2}, {5, 6}};
  s[1].intervals = {{3, 4}};
  s[2].intervals = {};  // the script drives it: never cued
  EXPECT_EQ(script::next_tap(s, 0).tap, 0);
  EXPECT_EQ(script::next_tap(s, 1).tap, 1) << "a start at now is running, not next";
  EXPECT_DOUBLE_EQ(script::next_tap(s, 1).in, 2);
  EXPECT_EQ(script::next_tap(s, 3.5).tap, 0);
  EXPECT_EQ(script::next_tap(s, 6).tap, -1);
  s[1].intervals = {{5, 7}};
  EXPECT_EQ(script::next_tap(s, 4).tap, 0) << "a tie goes to the first tap";
}

}  // namespace
}  // namespace pourlab::task
