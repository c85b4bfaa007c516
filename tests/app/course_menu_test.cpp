// The course in the window's menu (app/course_menu.hpp): the lock rule as the menu shows it,
// from hand-made standings, and the game's menu with a course (a locked exercise cannot be
// started: its card says why).
#include <gtest/gtest.h>

#include "app/course_menu.hpp"

namespace pourlab::app {
namespace {

records::Course three_steps() {
  records::Course c;
  c.name = "basics";
  c.title = "Pouring basics";
  for (const char* t : {"catch", "pour_to_mark", "skim"}) {
    records::CourseStep s;
    s.task_name = t;
    s.task_path = std::string("scripts/tasks/") + t + ".lua";
    s.pass_mark = 70;
    c.steps.push_back(s);
  }
  c.steps[2].pass_mark = 75;
  return c;
}

records::StepStanding step(std::optional<double> best, std::size_t attempts, bool passed, bool unlocked) {
  records::StepStanding s;
  s.best = best;
  s.attempts = attempts;
  s.passed = passed;
  s.unlocked = unlocked;
  return s;
}

TEST(CourseMenu, WithoutRecordsEveryExerciseIsOpenInTheCoursesOrder) {
  const auto c = three_steps();
  const auto menu = course_menu(c, nullptr);
  ASSERT_EQ(menu.size(), 3u);
  for (std::size_t i = 0; i < menu.size(); ++i) {
    EXPECT_EQ(menu[i].task, c.steps[i].task_path);
    EXPECT_FALSE(menu[i].locked);
    EXPECT_FALSE(menu[i].passed);
  }
  EXPECT_EQ(menu[2].stats, "75 to pass");
}

TEST(CourseMenu, PassedAreTickedTheNextIsOpenAndTheRestLockedSayingWhy) {
  const auto c = three_steps();
  records::CourseStanding st;
  st.trainee = "Ann";
  st.steps = {step(82, 3, true, true), step(55, 1, false, true), step(std::nullopt, 0, false, false)};
  st.next = 1;
  const auto menu = course_menu(c, &st);
  ASSERT_EQ(menu.size(), 3u);
  EXPECT_TRUE(menu[0].passed);
  EXPECT_FALSE(menu[0].locked);
  EXPECT_EQ(menu[0].stats, "best 82 / 100 in 3 attempts, passed");
  EXPECT_FALSE(menu[1].passed);
  EXPECT_FALSE(menu[1].locked);
  EXPECT_EQ(menu[1].stats, "best 55 / 100 in 1 attempt, 70 to pass");
  EXPECT_TRUE(menu[2].locked);
  EXPECT_FALSE(menu[2].passed);
  EXPECT_EQ(menu[2].stats, "locked: pass pour_to_mark first");
  EXPECT_NE(menu[2].locked_why.find("Pass pour_to_mark with 70 or more first"), std::string::npos) << menu[2].locked_why;
  EXPECT_NE(menu[2].locked_why.find("Pouring basics"), std::string::npos);
  const render::Card card = locked_card("Skim", menu[2]);
  EXPECT_EQ(card.headline, "Locked");
  EXPECT_EQ(card.kicker, "Skim");
  ASSERT_EQ(card.paragraphs.size(), 1u);
  EXPECT_EQ(card.paragraphs[0], menu[2].locked_why);
}

TEST(CourseMenu, AFirstStepNeverTriedIsOpenAndOnlyAbandonedAttemptsHaveNoBest) {
  const auto c = three_steps();
  records::CourseStanding st;
  st.steps = {step(std::nullopt, 2, false, true), step(std::nullopt, 0, false, false), step(std::nullopt, 0, false, false)};
  st.next = 0;
  const auto menu = course_menu(c, &st);
  EXPECT_FALSE(menu[0].locked);
  EXPECT_EQ(menu[0].stats, "no finished attempt in 2 attempts, 70 to pass");
  EXPECT_TRUE(menu[1].locked);
  EXPECT_TRUE(menu[2].locked);
  EXPECT_EQ(menu[2].stats, "locked: pass catch first") << "what opens it is the step the trainee is on";
  st.steps[0] = step(std::nullopt, 0, false, true);
  EXPECT_EQ(course_menu(c, &st)[0].stats, "not tried yet, 70 to pass");
}

TEST(CourseMenu, ACompletedCourseHasEverythingTickedAndNothingLocked) {
  const auto c = three_steps();
  records::CourseStanding st;
  st.steps = {step(90, 1, true, true), step(71, 2, true, true), step(80, 1, true, true)};
  for (const auto& e : course_menu(c, &st)) {
    EXPECT_TRUE(e.passed);
    EXPECT_FALSE(e.locked);
  }
}

}  // namespace
}  // namespace pourlab::app
