#pragma once
// The menu of a course (docs/records.md, "Courses"): with a signed-in trainee the window's menu
// lists the course's exercises in order, each with its best score and the mark that passes it;
// passed ones are ticked, the next unpassed one is open and the ones after it are locked (they
// cannot be started; the card says what to pass first). Without records (no trainee) every
// exercise is open. The standing itself (what counts as passed, what unlocks) is
// records/course.hpp's; this is only what the menu shows of it.
#include <filesystem>
#include <string>
#include <vector>

#include "records/course.hpp"
#include "render/render.hpp"

namespace pourlab::app {

struct CourseMenuEntry {
  std::filesystem::path task;  // the step's task file
  std::string stats;           // "best 82 / 100 in 3 attempts, 70 to pass"; "locked: ..."
  bool passed = false;         // ticked
  bool locked = false;         // cannot be started
  std::string locked_why;      // for the card: "Pass catch with 70 or more first ..."
};

/// One entry per step of `course`, in order. `standing` null: no records, everything open.
std::vector<CourseMenuEntry> course_menu(const records::Course& course, const records::CourseStanding* standing);

/// The card shown instead of the start card when a locked exercise is chosen.
render::Card locked_card(const std::string& title, const CourseMenuEntry& entry);

}  // namespace pourlab::app
