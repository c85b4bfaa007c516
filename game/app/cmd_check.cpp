// pourlab check TASK.lua: what an author runs before sharing a task. Loads it in the
// sandbox and plays its whole demo (every callback the task has gets called: setup, update,
// the event handlers that fire, score), then plays it again with nobody at the controls
// (--input still). Exit 0 and a one-line summary when the demo passes and the idle trainee
// scores at most 10; otherwise `file:line: message` on stderr and exit 2: a handler's error
// (with the simulated time it happened at), a demo that does not pass (its score and the
// items it lost most on), or an idle trainee who would score (the items that paid him).
// --quick runs only the first seconds of the demo, as the check did before (issue 16).
// A course file (`--course NAME|FILE`, or a file in a folder named courses/) is checked as a
// course: loaded in the sandbox with all its checks (docs/records.md, "Courses"), and each of
// its tasks loaded and set up.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/commands.hpp"
#include "app/support_numbers.hpp"
#include "app/support_play.hpp"
#include "records/course_script.hpp"
#include "task/data_dir.hpp"
#include "task/input_speed_check.hpp"
#include "task/input_still.hpp"
#include "task/session.hpp"
#include "task/session_result.hpp"

namespace pourlab::app {
namespace {

// The most an idle trainee may score: doing nothing must not look like doing the task.
constexpr double kIdleScoreLimit = 10;

struct CheckArgs {
  std::string task;
  std::string course;  // --course NAME|FILE
  bool quick = false;
  double seconds = 3;
  std::uint64_t seed = 1;
  bool json = false;
};

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string seconds_text(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", t);
  return buf;
}

// "spilled 4/20 (12 cc)": an item as the check's messages name it.
std::string item_text(const task::BreakdownItem& b) {
  std::string s = b.what;
  if (b.points && b.max) s += " " + number(*b.points) + "/" + number(*b.max);
  if (b.value) s += " (" + number(*b.value) + (b.unit.empty() ? "" : " " + b.unit) + ")";
  return s;
}

// The (at most three) items that lost the most points, or that earned the most: what a
// failing demo or a paid idle trainee should look at first.
std::string ranked_items(const task::TaskScore& score, bool by_lost) {
  std::vector<const task::BreakdownItem*> items;
  for (const auto& b : score.breakdown)
    if (b.points && b.max) items.push_back(&b);
  auto key = [by_lost](const task::BreakdownItem* b) { return by_lost ? *b->max - *b->points : *b->points; };
  std::stable_sort(items.begin(), items.end(), [&](auto* x, auto* y) { return key(x) > key(y); });
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < 3; ++i) {
    if (key(items[i]) <= 0) break;
    out += (out.empty() ? "" : ", ") + item_text(*items[i]);
  }
  return out.empty() ? "no item" : out;
}

// Plays the session to its end (or for `seconds`), naming the simulated time when a
// callback fails: "x.lua:12: boom in update() at t = 3.52 s of the demo".
task::TaskScore play(task::Session& session, double seconds, const std::string& who) {
  try {
    const double dt = session.world().def().dt;
    const long slots = seconds > 0 ? static_cast<long>(seconds / dt + 0.5) : -1;
    for (long i = 0; (slots < 0 || i < slots) && !session.finished(); ++i) session.run_steps(1);
    return session.score();
  } catch (const script::ScriptError& e) {
    const std::string when = "t = " + number(session.time()) + " s of " + who;
    throw script::ScriptError(e.rule(), e.file(), e.line(), e.message(),
                              e.context().empty() ? "the session at " + when : e.context() + " at " + when,
                              e.traceback());
  }
}

task::SessionOptions options(const CheckArgs& a) {
  task::SessionOptions opts;
  opts.task = task::resolve_task(a.task);  // "catch": the shipped exercise
  opts.seed = a.seed;
  print_to_terminal(opts);
  return opts;
}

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
  task::Session session(options(a));
  const task::SpeedCheck* speed = nullptr;
  if (session.has_demo()) {
    auto checked = std::make_unique<task::SpeedCheck>(session.demo_input(), session.world().def().dt,
                                                      task::kMaxHandSpeedCmPerS);
    speed = checked.get();
    session.set_input(std::move(checked));
  }
  const task::TaskScore score = play(session, a.quick ? a.seconds : 0, session.has_demo() ? "the demo" : "a still run");
  const auto& file = session.task_file();
  if (speed && speed->violation())
    throw script::ScriptError(script::Rule::task_api, file, 0,
                              "the demo moves the held vessel at " + number(speed->violation()->speed / 100) +
                                  " m/s at t = " + seconds_text(speed->violation()->time) + " s, faster than a hand (" +
                                  number(task::kMaxHandSpeedCmPerS / 100) +
                                  " m/s): start from where setup puts it and move it smoothly (poses.keyframes, poses.approach)",
                              "demo()");
  if (!a.quick && session.has_demo() && !score.passed)
    throw script::ScriptError(script::Rule::task_api, file, 0,
                              "the demo does not pass: it scores " + number(score.score) + "; it lost most on " +
                                  ranked_items(score, true) +
                                  " (pourlab play " + file + " --input demo shows the whole breakdown)");
  std::optional<task::TaskScore> idle;
  if (!a.quick) {
    task::Session still(options(a));
    still.set_input(std::make_unique<task::StillInput>());
    idle = play(still, 0, "--input still");
    if (idle->score > kIdleScoreLimit)
      throw script::ScriptError(script::Rule::task_api, file, 0,
                                "an idle trainee (--input still) scores " + number(idle->score) + ", over " +
                                    number(kIdleScoreLimit) + "; it earns " + ranked_items(*idle, false) +
                                    ": score what the trainee did, not how the scene started (scripts/README.md, "
                                    "\"score\")");
  }
  const auto& w = session.world();
  if (a.json) {
    nlohmann::json j = {{"task", file},
                        {"ok", true},
                        {"quick", a.quick},
                        {"title", session.title()},
                        {"vessels", w.vessel_count()},
                        {"taps", w.tap_count()},
                        {"time_limit", session.time_limit()},
                        {"demo", session.has_demo()},
                        {"seconds_run", w.time()},
                        {"score_then", score.score},
                        {"passed_then", score.passed},
                        {"idle_score", idle ? nlohmann::json(idle->score) : nlohmann::json(nullptr)}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::string what;
    if (a.quick)
      what = std::string(session.has_demo() ? "demo ran" : "no demo; ran still for") + " " + number(w.time()) +
             " s: score " + number(score.score) + (score.passed ? " (passed already)" : "");
    else
      what = (session.has_demo() ? "the demo passes with " + number(score.score) + " in " + number(w.time()) + " s"
                                 : std::string("no demo (nothing shows it can be passed)")) +
             "; an idle trainee scores " + number(idle->score);
    std::printf("%s: ok -- \"%s\", %zu vessels, %zu taps, time limit %.0f s; %s\n", file.c_str(),
                session.title().c_str(), w.vessel_count(), w.tap_count(), session.time_limit(), what.c_str());
  }
  return 0;
}

}  // namespace

void register_check(CLI::App& app, Selected& selected) {
  auto args = std::make_shared<CheckArgs>();
  auto* cmd = app.add_subcommand(
      "check", "Check a task script before sharing it: load it in the sandbox, play its whole demo, and play it\n"
               "with nobody at the controls. Exit 0 and a summary; or 2 and file:line: message when it does not\n"
               "load, a handler fails, the demo does not pass, or an idle trainee scores over 10.");
  cmd->add_option("task", args->task,
                  "The task file, e.g. scripts/tasks/catch.lua, or a shipped exercise's name (catch); a file in "
                  "courses/ is a course");
  cmd->add_option("--course", args->course, "Check a course instead: a name (basics) or a course file");
  cmd->add_flag("--quick", args->quick,
                "Only load it and run the first --seconds of the demo (no pass or idle check)");
  add_number_option(*cmd, "--seconds", args->seconds, "With --quick: seconds of the demo to run", 0.0, 600.0);
  add_seed_option(*cmd, args->seed, "Seed of the world's generator and of math.random");
  cmd->add_flag("--json", args->json, "Print one JSON object instead of the summary line (also on failure)");
  cmd->callback([args, &selected] {
    if (args->task.empty() == args->course.empty())
      throw CLI::ValidationError("check", "give a TASK file or --course NAME|FILE (one of them)");
    selected.run = [args] { return run_check(*args); };
    selected.json = &args->json;
  });
}

}  // namespace pourlab::app
