// pourlab play TASK.lua: plays an exercise -- headless with the task's demo by default, in a
// window when a display is present and asked for -- and reports the score. Exit 0 passed,
// 1 not passed, 2 bad usage or a bad task (file:line: message on stderr).
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "app/commands.hpp"
#include "app/support_play.hpp"
#include "script/script_error.hpp"
#include "task/recorder.hpp"
#include "task/replay_outcome.hpp"
#include "task/replay_session.hpp"
#include "task/session_result.hpp"

namespace pourlab::app {
namespace {

struct PlayArgs {
  std::string task;
  std::string input = "demo";
  long frames = 0;
  std::uint64_t seed = 1;
  bool json = false;
  std::string record;  // --record FILE (issue 7): write the session as a replay
  view::DisplayOptions display;
};

int run_play(const PlayArgs& a) {
  try {
    task::SessionOptions opts;
    opts.task = a.task;
    opts.seed = a.seed;
    task::Session session(opts);
    std::unique_ptr<view::Display> display;
    // The demo plays headless unless a window or pictures are asked for; every other
    // input needs the window's events or a device, and a window when there is a display.
    const bool needs_window = a.input == "mouse" || a.input == "gamepad";
    if (needs_window || a.display.mode == view::DisplayMode::window || a.display.wants_pictures() ||
        (a.display.mode == view::DisplayMode::automatic && a.input != "demo" && a.input.rfind("replay:", 0) != 0))
      display = view::Display::open(a.display);
    session.set_input(make_input(a.input, session, display.get()));
    // --record: every sample the session takes passes the step hook into the recorder; the
    // file is written once, with the result, when the session has ended.
    std::unique_ptr<task::Recorder> recorder;
    if (!a.record.empty()) {
      recorder = std::make_unique<task::Recorder>(task::replay_header(session));
      session.set_step_hook([r = recorder.get()](long step, const task::InputSample& s) { r->record(step, s); });
    }
    const PlayOutcome out = run_session(session, display.get(), a.frames);
    const nlohmann::json result = task::session_json(session, out.score, out.frames);
    if (recorder) recorder->save(a.record, task::recordable_result(result));
    if (a.json)
      std::cout << result.dump(2) << "\n";
    else
      std::cout << task::session_report(session, out.score, out.frames);
    return out.score.passed ? 0 : 1;
  } catch (const script::ScriptError& e) {
    std::fprintf(stderr, "%s\n", e.what());  // file:line: message, as authors expect
    return 2;
  }
}

}  // namespace

void register_play(CLI::App& app, Selected& selected) {
  auto args = std::make_shared<PlayArgs>();
  auto* cmd = app.add_subcommand("play", "Play an exercise (a task script) and score it.\n"
                                         "Headless with the task's demo by default; exit 0 passed, 1 not passed, 2 bad input.");
  cmd->add_option("task", args->task, "The task file, e.g. scripts/tasks/catch.lua")->required();
  cmd->add_option("--input", args->input,
                  "Who moves the held vessel: demo (the task's own demonstration), mouse, gamepad "
                  "(the window), tracker:PORT (the serial tracker), replay:FILE (a recorded session)")
      ->capture_default_str();
  cmd->add_option("--frames", args->frames, "Stop after N frames (0 = at the task's time limit)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", args->seed, "Seed of the world's generator and of math.random")->capture_default_str();
  cmd->add_flag("--json", args->json,
                "Print one JSON object: task, score, passed, breakdown, ledger, frames, sim_ms_per_step, ...");
  cmd->add_option("--record", args->record,
                  "Record the session as a replay FILE (docs/replay-format.md; play it with pourlab replay FILE)");
  view::add_display_options(*cmd, args->display);
  cmd->callback([args, &selected] { selected.run = [args] { return run_play(*args); }; });
}

}  // namespace pourlab::app
