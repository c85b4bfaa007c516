#pragma once
// A course (docs/records.md, "Courses"): an ordered list of exercises, each with a pass mark,
// and where a trainee stands in it. A course file is Lua (scripts/courses/NAME.lua) and is
// loaded by course_script.hpp; this half needs no Lua, only the records, so the window's
// menu and `pourlab records --course` read standings the same way.
//
// The rules of standing:
// * an exercise is known by its task file's stem ("catch"), as everywhere in the records
//   (the report's exercises, the xAPI activity ids); every attempt at that task counts,
//   whether it was played inside the course or not;
// * `attempts` counts every recorded attempt, abandoned ones too; `best` and `passed` come
//   from the attempts that ran to their end (finished or timed out): an abandoned attempt has
//   no verdict;
// * a step is passed when one such attempt scored at least its pass mark (the course's mark
//   replaces the task's own verdict inside a course);
// * the first step is always unlocked, each next one once the one before it is passed.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "records/records_store.hpp"

namespace pourlab::records {

struct CourseStep {
  std::filesystem::path task_path;  // the task file (resolved under scripts/tasks)
  std::string task_name;            // its stem: "catch"
  double pass_mark = 0;             // a score, 0..100
  int line = 0;                     // where the course file names it (messages)
};

struct Course {
  std::filesystem::path file;  // the course file
  std::string name;            // its stem: "basics" (the `course` column of attempts played in it)
  std::string title, brief;
  std::vector<CourseStep> steps;  // in order, at least one, each task once
};

struct StepStanding {
  std::optional<double> best;  // best score of an attempt that ran to its end; none yet
  std::size_t attempts = 0;    // every attempt at the task, abandoned ones too
  bool passed = false;         // best >= the step's pass mark
  bool unlocked = false;       // the first step, or the step before it is passed
};

struct CourseStanding {
  std::string trainee;
  std::vector<StepStanding> steps;  // one per course step, in order
  /// The first unlocked step not passed yet: what to play next; none when all are passed.
  std::optional<std::size_t> next;
  bool completed() const { return !next.has_value(); }
};

/// Where `trainee` stands in `course` (no attempts: the first step unlocked, nothing passed).
CourseStanding course_standing(const RecordsStore& store, const Course& course, const std::string& trainee);
/// Every trainee of the records, sorted by name (or only `trainee` when given), from one query.
std::vector<CourseStanding> course_standings(const RecordsStore& store, const Course& course,
                                             const std::string& trainee = {});

/// The course and its standings as `records --course --json` prints them:
/// {"course": {name, title, brief, file, steps: [{task, task_file, pass_mark}]},
///  "trainees": [{trainee, completed, next, steps: [{task, best, attempts, passed, unlocked}]}]}
nlohmann::json course_json(const Course& course);
nlohmann::json standings_json(const Course& course, const std::vector<CourseStanding>& standings);

}  // namespace pourlab::records
