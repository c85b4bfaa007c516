// pourlab check TASK.lua: what an author runs before sharing a task. Loads it in the
// sandbox, runs setup and a few seconds of its demo (every callback the task has gets
// called: update, the event handlers that fire, score), and prints a one-line summary, or
// `file:line: message` on stderr and exit 2. A course file (`--course NAME|FILE`, or a file in
// a folder named courses/) is checked as a course: loaded in the sandbox with all its checks
// (docs/records.md, "Courses"), and each of its tasks loaded and set up.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/commands.hpp"
#include "app/support_numbers.hpp"
#include "records/course_script.hpp"
#include "task/data_dir.hpp"
#include "task/session.hpp"
#include "task/session_result.hpp"

namespace pourlab::app {
namespace {

struct CheckArgs {
  std::string task;
  std::string course;  // --course NAME|FILE
  double seconds = 3;
  std::uint64_t seed = 1;
  bool json = false;
};

int check_course(const CheckArgs& a) {
  const records::Course course = records::load_course(records::course_file(a.course));
  nlohmann::json steps = nlohmann::json::array();
  std::string list;
  for (const auto& s : course.steps) {
    task::SessionOptions opts;
    opts.task = s.task_path;
    opts.seed = a.seed;
    const task::Session session(opts);  // loads the task and runs its setup: a broken one throws
    steps.push_back({{"task", s.task_name}, {"title", session.title()}, {"pass_mark", s.pass_mark}});
    list += (list.empty() ? "" : ", ") + s.task_name + " (" + std::to_string(static_cast<int>(s.pass_mark)) + ")";
  }
  if (a.json)
    std::cout << nlohmann::json{{"course", course.file.string()}, {"ok", true}, {"title", course.title}, {"steps", steps}}.dump(2)
              << "\n";
  else
    std::printf("%s: ok -- course \"%s\", %zu exercises: %s\n", course.file.string().c_str(), course.title.c_str(),
                course.steps.size(), list.c_str());
  return 0;
}

int run_check(const CheckArgs& a) {
  if (!a.course.empty()) return check_course(a);
  if (std::filesystem::absolute(a.task).parent_path().filename() == "courses") {
    CheckArgs as_course = a;
    as_course.course = a.task;
    return check_course(as_course);
  }
  task::SessionOptions opts;
  opts.task = task::resolve_task(a.task);  // "catch": the shipped exercise
  opts.seed = a.seed;
  task::Session session(opts);
  if (session.has_demo()) session.set_input(session.demo_input());
  const double dt = session.world().def().dt;
  const long slots = static_cast<long>(a.seconds / dt + 0.5);
  for (long i = 0; i < slots && !session.finished(); ++i) session.run_steps(1);
  const task::TaskScore score = session.score();
  const auto& w = session.world();
  if (a.json) {
    nlohmann::json j = {{"task", session.task_file()},  {"ok", true},
                        {"title", session.title()},    {"vessels", w.vessel_count()},
                        {"taps", w.tap_count()},       {"time_limit", session.time_limit()},
                        {"demo", session.has_demo()},  {"seconds_run", w.time()},
                        {"score_then", score.score},   {"passed_then", score.passed}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%s: ok -- \"%s\", %zu vessels, %zu taps, time limit %.0f s; %s %.1f s: score %.1f%s\n",
                session.task_file().c_str(), session.title().c_str(), w.vessel_count(), w.tap_count(),
                session.time_limit(), session.has_demo() ? "demo ran" : "no demo; ran still for", w.time(),
                score.score, score.passed ? " (passed already)" : "");
  }
  return 0;
}

}  // namespace

void register_check(CLI::App& app, Selected& selected) {
  auto args = std::make_shared<CheckArgs>();
  auto* cmd = app.add_subcommand("check", "Check a task script before sharing it: load it in the sandbox, run setup\n"
                                          "and a few seconds of its demo. Exit 0 and a summary, or 2 and file:line: message.");
  cmd->add_option("task", args->task,
                  "The task file, e.g. scripts/tasks/catch.lua, or a shipped exercise's name (catch); a file in "
                  "courses/ is a course");
  cmd->add_option("--course", args->course, "Check a course instead: a name (basics) or a course file");
  add_number_option(*cmd, "--seconds", args->seconds, "Seconds of the demo to run", 0.0, 600.0);
  add_seed_option(*cmd, args->seed, "Seed of the world's generator and of math.random");
  cmd->add_flag("--json", args->json, "Print one JSON object instead of the summary line");
  cmd->callback([args, &selected] {
    if (args->task.empty() == args->course.empty())
      throw CLI::ValidationError("check", "give a TASK file or --course NAME|FILE (one of them)");
    selected.run = [args] { return run_check(*args); };
  });
}

}  // namespace pourlab::app
