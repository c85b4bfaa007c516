// pourlab play [TASK.lua]: plays an exercise -- headless with the task's demo by default, in
// a window when a display is present and asked for -- and reports the score. Exit 0 passed,
// 1 not passed, 2 bad usage or a bad task (file:line: message on stderr). In a window (and
// with no --frames cap) it is the game of support_game.hpp: restart, a result screen, a
// script's error on screen, and with --menu (or without TASK) the menu of exercises.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "app/commands.hpp"
#include "app/screen_cards.hpp"
#include "app/screen_sign_in.hpp"
#include "app/support_game.hpp"
#include "app/support_numbers.hpp"
#include "app/support_play.hpp"
#include "core/errors.hpp"
#include "core/text_quote.hpp"
#include "records/attempt_recording.hpp"
#include "records/attempt_signing.hpp"
#include "records/records_store.hpp"
#include "records/trainee_name.hpp"
#include "task/data_dir.hpp"
#include "task/input_tracker.hpp"
#include "task/recorder.hpp"
#include "task/replay_outcome.hpp"
#include "task/replay_session.hpp"
#include "task/session_result.hpp"
#include "task/signing.hpp"

namespace pourlab::app {
namespace {

// --frames at most this: 190 days at 60 frames a second (no task runs that long).
constexpr std::int64_t kMaxFrames = 1'000'000'000;

struct PlayArgs {
  std::string task;
  std::string input;  // --input; empty = default_input(): the mouse in a window, else demo
  bool raw_pose = false;  // --raw-pose: a tracker input without smoothing and prediction
  long frames = 0;
  std::uint64_t seed = 1;
  bool json = false;
  std::string record;  // --record FILE (issue 7): write the session as a replay
  bool menu = false;   // --menu: the menu of exercises after TASK (or at once without TASK)
  std::string tasks;   // --tasks DIR: the menu's folder (default DATA/scripts/tasks, task/data_dir.hpp)
  std::string trainee;  // --trainee NAME (issue 15): record the attempt in the records
  std::string records;  // --records FILE (default records::default_records_path())
  view::DisplayOptions display;
};

/// The input the session gets: --input, else the display's default; --raw-pose adds `raw`
/// to a tracker's spec (tracker/pose_filter.hpp is then bypassed).
std::string chosen_input(const PlayArgs& a, const view::Display* display) {
  std::string spec = a.input.empty() ? default_input(display) : a.input;
  if (a.raw_pose) {
    if (!task::is_tracker_spec(spec))
      throw InputError("--raw-pose: the input " + quote(spec) + " is not a tracker (tracker:PORT or opentrack[:PORT])");
    spec += ",raw";
  }
  return spec;
}

// What a session keeps while it runs: its replay (for --record, and for the records, which
// keep the replay's bytes) and, with --trainee, the attempt being recorded.
struct Recording {
  std::unique_ptr<task::Recorder> replay;
  std::unique_ptr<records::AttemptRecording> attempt;
};

// The records --trainee writes to, opened (and checked) before anything is played, so a bad
// records file is refused before the trainee starts; null without --trainee.
std::unique_ptr<records::RecordsStore> open_records(const PlayArgs& a) {
  if (a.trainee.empty()) return nullptr;
  records::check_trainee_name(a.trainee);
  const std::filesystem::path file = a.records.empty() ? records::default_records_path() : std::filesystem::path(a.records);
  return std::make_unique<records::RecordsStore>(records::RecordsStore::open_for_writing(file));
}

// Every sample the session takes passes the step hook into the recorder (and the attempt's
// pour curve); the replay file is written once, with the result, when the session has ended.
Recording start_recording(const PlayArgs& a, task::Session& session) {
  Recording r;
  if (a.record.empty() && a.trainee.empty()) return r;
  r.replay = std::make_unique<task::Recorder>(task::replay_header(session));
  if (!a.trainee.empty()) r.attempt = std::make_unique<records::AttemptRecording>(session, a.trainee);
  session.set_step_hook([rep = r.replay.get(), att = r.attempt.get(), &session](long step, const task::InputSample& x) {
    rep->record(step, x);
    if (att) att->on_step(session);
  });
  return r;
}

// A session that has ended: its recording saved (when one is kept), its attempt added to the
// records (with --trainee), and its result shown on the terminal (human or --json). Returns
// play's exit code for it.
int finish_session(const PlayArgs& a, const task::Session& session, const PlayOutcome& out, const Recording& rec,
                   records::RecordsStore* store, const task::SigningKey* key, std::optional<records::Attempt>* added = nullptr) {
  const nlohmann::json result = task::session_json(session, out.score, out.frames);
  if (rec.replay && !a.record.empty()) {
    // Signed with the installation's key, so `pourlab replay` can tell an edited file.
    rec.replay->save(a.record, task::recordable_result(result),
                     [key](std::string_view text) { return task::sign(*key, text); });
  }
  if (rec.attempt && store) {
    const auto replay = task::encode_replay(rec.replay->finish(task::recordable_result(result)));
    records::Attempt attempt = rec.attempt->finish(session, out.score, out.quit, replay);
    if (key) records::sign_attempt(attempt, *key);  // the records' replay is signed like a --record file
    store->add(attempt);
    if (added) *added = attempt;
    std::cerr << "recorded attempt " << attempt.id << " (" << attempt.outcome << ") of " << quote(a.trainee) << " in "
              << quote(store->path().string(), 200) << "\n";
  }
  if (a.json)
    std::cout << result.dump(2) << "\n";
  else
    std::cout << task::session_report(session, out.score, out.frames);
  return out.score.passed ? 0 : 1;
}

// --record or --trainee: the installation's signing key, loaded (or made) before the session,
// so a bad key file is found before anything is played rather than after.
std::optional<task::SigningKey> signing_key(const PlayArgs& a) {
  if (a.record.empty() && a.trainee.empty()) return std::nullopt;
  return task::load_or_create_key();
}

int run_windowed_game(const PlayArgs& a, view::Display& display);

// In a window with --records and no --trainee: the sign-in screen first, then the game as
// the trainee chosen or typed there (leaving the sign-in leaves the game).
int sign_in_then_play(const PlayArgs& a, view::Display& display) {
  std::vector<std::string> trainees = records::RecordsStore::open_for_writing(a.records).trainees();
  const auto name = sign_in_screen(display, trainees, std::chrono::milliseconds(16));
  if (!name) return 0;
  PlayArgs signed_in = a;
  signed_in.trainee = *name;
  return run_windowed_game(signed_in, display);
}

// In a window without a frame cap: the game (menu, restart, result and error screens).
int run_windowed_game(const PlayArgs& a, view::Display& display) {
  const auto key = signing_key(a);
  GameOptions g;
  g.menu = a.menu || a.task.empty();
  if (g.menu) {
    g.tasks = tasks_in(a.tasks.empty() ? task::data_dir() / "scripts" / "tasks" : std::filesystem::path(a.tasks));
  }
  if (!a.task.empty()) {
    const std::filesystem::path task = std::filesystem::absolute(a.task).lexically_normal();
    auto same = [&](const std::filesystem::path& p) { return std::filesystem::absolute(p).lexically_normal() == task; };
    auto it = std::find_if(g.tasks.begin(), g.tasks.end(), same);
    if (it == g.tasks.end()) it = g.tasks.insert(g.tasks.begin(), a.task);
    g.first = static_cast<int>(it - g.tasks.begin());
  }
  g.input = chosen_input(a, &display);
  g.seed = a.seed;
  g.log = &std::cerr;
  const auto store = open_records(a);
  Recording recording;
  g.on_start = [&](task::Session& s) { recording = start_recording(a, s); };
  int code = 0;
  std::optional<records::Attempt> recorded;  // the attempt just added, for the result screen
  g.on_end = [&](task::Session& s, const PlayOutcome& out) {
    recorded.reset();
    code = finish_session(a, s, out, recording, store.get(), key ? &*key : nullptr, &recorded);
  };
  if (store) g.menu_stats = [&](const std::filesystem::path& task) { return menu_stats(*store, a.trainee, task); };
  g.history = [&]() -> std::optional<AttemptHistory> {
    if (!store || !recorded) return std::nullopt;
    return attempt_history(*store, *recorded);
  };
  const auto last = run_game(g, display);
  // A trainee leaving the menu ends a game, not a failed test; one exercise keeps play's codes.
  return g.menu || !last ? 0 : code;
}

int run_play(const PlayArgs& a) {
  std::unique_ptr<view::Display> display;
  // The demo plays headless unless a window or pictures are asked for; every other
  // input needs the window's events or a device, and a window when there is a display.
  // Without --input that is the demo's rule; a window, once open, defaults to the mouse.
  const std::string input = a.input.empty() ? "demo" : a.input;
  const bool needs_window = input == "mouse" || input == "gamepad" || a.menu || a.task.empty();
  if (needs_window || a.display.mode == view::DisplayMode::window || a.display.wants_pictures() ||
      (a.display.mode == view::DisplayMode::automatic && input != "demo" && input.rfind("replay:", 0) != 0))
    display = view::Display::open(a.display);
  if (display && display->describe() == "window" && a.frames == 0)
    return a.trainee.empty() && !a.records.empty() ? sign_in_then_play(a, *display) : run_windowed_game(a, *display);
  if (a.task.empty() || a.menu)
    throw InputError("play: the menu needs a window (a display, or --display window); "
                     "give a TASK to play headless");
  const auto store = open_records(a);
  const auto key = signing_key(a);
  task::SessionOptions opts;
  opts.task = a.task;
  opts.seed = a.seed;
  print_to_terminal(opts);
  task::Session session(opts);
  session.set_input(make_input(chosen_input(a, display.get()), session, display.get()));
  const Recording recording = start_recording(a, session);
  const PlayOutcome out = run_session(session, display.get(), a.frames);
  return finish_session(a, session, out, recording, store.get(), key ? &*key : nullptr);
}

}  // namespace

void register_play(CLI::App& app, Selected& selected) {
  auto args = std::make_shared<PlayArgs>();
  auto* cmd = app.add_subcommand("play", "Play an exercise (a task script) and score it.\n"
                                         "Headless with the task's demo by default; exit 0 passed, 1 not passed, 2 bad input.");
  cmd->add_option("task", args->task,
                  "The task file, e.g. scripts/tasks/catch.lua, or a shipped exercise's name (catch); without it, in a window, the menu");
  cmd->add_flag("--menu", args->menu,
                "In a window: go on to the menu of exercises after TASK (Enter on its result)");
  cmd->add_option("--tasks", args->tasks, "The menu's folder of task files (default: the shipped exercises, DATA/scripts/tasks; docs/install.md)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--input", args->input,
                  "Who moves the held vessel: demo (the task's own demonstration), still (nobody: the idle "
                  "trainee), mouse, gamepad (the window), tracker:PORT (the serial tracker), opentrack[:PORT] (opentrack's "
                  "UDP output, port 4242 by default), replay:FILE (a recorded session). Default: in a window the tracker of $POURLAB_TRACKER, else a plugged-in gamepad, else "
                  "the mouse; without a window the demo");
  cmd->add_flag("--raw-pose", args->raw_pose,
                "A tracker input's pose as it comes: no smoothing (One Euro filter) and no prediction over its latency");
  add_whole_option(*cmd, "--frames", args->frames,
                   "Stop after N frames (0 = at the task's time limit); in a window, N > 0 plays without the game's screens",
                   0, kMaxFrames);
  add_seed_option(*cmd, args->seed, "Seed of the world's generator and of math.random");
  cmd->add_flag("--json", args->json,
                "Print one JSON object: task, score, passed, breakdown, ledger, frames, sim_ms_per_step, ...");
  cmd->add_option("--record", args->record,
                  "Record the session as a replay FILE (docs/replay-format.md; play it with pourlab replay FILE)");
  cmd->add_option("--trainee", args->trainee,
                  "Record the attempt in the training records under this trainee's name (any Unicode, at most 200 "
                  "characters; docs/records.md)");
  cmd->add_option("--records", args->records,
                  "The records database (default $POURLAB_RECORDS, else $XDG_DATA_HOME/pourlab/records.sqlite, else "
                  "~/.local/share/pourlab/records.sqlite); in a window without --trainee, a sign-in screen asks who "
                  "is training");
  view::add_display_options(*cmd, args->display);
  cmd->callback([args, &selected] {
    selected.run = [args] {
      PlayArgs a = *args;
      if (!a.task.empty()) a.task = task::resolve_task(a.task).string();  // "catch": the shipped exercise
      return run_play(a);
    };
    selected.json = &args->json;
  });
}

}  // namespace pourlab::app
