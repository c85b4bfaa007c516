// pourlab check TASK.lua: what an author runs before sharing a task. Loads it in the
// sandbox, runs setup and a few seconds of its demo (every callback the task has gets
// called: update, the event handlers that fire, score), and prints a one-line summary, or
// `file:line: message` on stderr and exit 2.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/commands.hpp"
#include "app/support_numbers.hpp"
#include "app/support_play.hpp"
#include "task/session.hpp"
#include "task/session_result.hpp"

namespace pourlab::app {
namespace {

struct CheckArgs {
  std::string task;
  double seconds = 3;
  std::uint64_t seed = 1;
  bool json = false;
};

int run_check(const CheckArgs& a) {
  task::SessionOptions opts;
  opts.task = a.task;
  opts.seed = a.seed;
  print_to_terminal(opts);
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
  cmd->add_option("task", args->task, "The task file, e.g. scripts/tasks/catch.lua")->required();
  add_number_option(*cmd, "--seconds", args->seconds, "Seconds of the demo to run", 0.0, 600.0);
  add_seed_option(*cmd, args->seed, "Seed of the world's generator and of math.random");
  cmd->add_flag("--json", args->json, "Print one JSON object instead of the summary line");
  cmd->callback([args, &selected] { selected.run = [args] { return run_check(*args); }; });
}

}  // namespace pourlab::app
