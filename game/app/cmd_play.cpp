// pourlab play [TASK.lua]: plays an exercise -- headless with the task's demo by default, in
// a window when a display is present and asked for -- and reports the score. Exit 0 passed,
// 1 not passed, 2 bad usage or a bad task (file:line: message on stderr). In a window (and
// with no --frames cap) it is the game of support_game.hpp: restart, a result screen, a
// script's error on screen, and with --menu (or without TASK) the menu of exercises.
#include <signal.h>

#include <algorithm>
#include <csignal>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "app/attempt_replay_path.hpp"
#include "app/commands.hpp"
#include "app/course_menu.hpp"
#include "app/instructor_settings.hpp"
#include "app/screen_cards.hpp"
#include "app/screen_sign_in.hpp"
#include "app/session_sound.hpp"
#include "app/session_touch.hpp"
#include "app/support_game.hpp"
#include "app/support_numbers.hpp"
#include "app/support_play.hpp"
#include "app/support_stereo.hpp"
#include "app/task_watch.hpp"
#include "core/errors.hpp"
#include "core/text_quote.hpp"
#include "records/attempt_recording.hpp"
#include "records/attempt_signing.hpp"
#include "records/course_script.hpp"
#include "records/records_store.hpp"
#include "records/trainee_name.hpp"
#include "script/script_error.hpp"
#include "script/language_text.hpp"
#include "task/data_dir.hpp"
#include "task/input_tracker.hpp"
#include "task/recorder.hpp"
#include "task/replay_outcome.hpp"
#include "task/replay_session.hpp"
#include "task/session_result.hpp"
#include "task/signing.hpp"
#include "view/ui_words.hpp"

namespace pourlab::app {
namespace {

// --frames at most this: 190 days at 60 frames a second (no task runs that long).
constexpr std::int64_t kMaxFrames = 1'000'000'000;

struct PlayArgs {
  std::string task;
  StereoArgs stereo;  // --stereo, --eye-separation, --screen-size, --viewing-distance, --head-station
  std::string input;  // --input; empty = default_input(): the mouse in a window, else demo
  bool raw_pose = false;  // --raw-pose: a tracker input without smoothing and prediction
  long frames = 0;
  std::uint64_t seed = 1;
  bool json = false;
  std::string record;  // --record FILE (issue 7) or DIR (one replay per attempt: app/attempt_replay_path.hpp)
  bool menu = false;   // --menu: the menu of exercises after TASK (or at once without TASK)
  std::string tasks;   // --tasks DIR: the menu's folder (default DATA/scripts/tasks, task/data_dir.hpp)
  std::string trainee;  // --trainee NAME (issue 15): record the attempt in the records
  std::string records;  // --records FILE (default records::default_records_path())
  std::string course;   // --course NAME|FILE|none: the signed-in trainee's menu (default basics)
  std::string settings;  // --settings FILE (app/instructor_settings.hpp); the flags below win
  bool hide_volumes = false, no_pause = false;
  int max_attempts = -1;  // -1: the file's (or none)
  bool watch = false;     // --watch: play again on every save of the task (or a lib/ file)
  long watch_count = 0;   // --watch-count N: end after N plays (0 = at SIGINT / SIGTERM)
  std::string audio_out;  // --audio-out FILE.wav: the session's sound (docs/audio.md)
  bool mute = false;      // --mute: no sound device in the window
  bool no_rumble = false; // --no-rumble: the gamepad's motors stay still (docs/rendering.md, "Touch")
  std::string lang;     // --lang CODE (default from LC_ALL / LC_MESSAGES / LANG, view/ui_words.hpp)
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
  std::chrono::system_clock::time_point started;  // names the replay file of --record DIR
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
// `course`: the course the attempt is played in (its name, the attempt's `course` column).
Recording start_recording(const PlayArgs& a, task::Session& session, const std::string& course = {}) {
  Recording r;
  if (a.record.empty() && a.trainee.empty()) return r;
  r.replay = std::make_unique<task::Recorder>(task::replay_header(session));
  r.started = std::chrono::system_clock::now();
  if (!a.trainee.empty()) r.attempt = std::make_unique<records::AttemptRecording>(session, a.trainee, course);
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
                   records::RecordsStore* store, const task::SigningKey* key, std::optional<records::Attempt>* added = nullptr,
                   const std::optional<nlohmann::json>& touch = std::nullopt) {
  nlohmann::json result = task::session_json(session, out.score, out.frames);
  // What the gamepad's motors were sent: in the result (and so the replay) only when
  // something was, so every other result and replay is as it was.
  if (touch) result["touch"] = *touch;
  if (rec.replay && !a.record.empty()) {
    const bool folder = is_record_folder(a.record);
    const std::string file =
        folder ? attempt_replay_path(a.record, session.task_path(), rec.started).string() : a.record;
    // Signed with the installation's key, so `pourlab replay` can tell an edited file.
    rec.replay->save(file, task::recordable_result(result),
                     [key](std::string_view text) { return task::sign(*key, text); });
    if (folder) std::cerr << "recorded replay " << quote(file, 300) << "\n";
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

// --settings FILE, then the flags over it.
InstructorSettings instructor_settings(const PlayArgs& a) {
  InstructorSettings s = a.settings.empty() ? InstructorSettings{} : load_settings(a.settings);
  if (a.hide_volumes) s.hide_volumes = true;
  if (a.no_pause) s.allow_pause = false;
  if (a.max_attempts >= 0) s.max_attempts = a.max_attempts;
  return s;
}

// The course of a signed-in trainee's menu: --course, else the shipped `basics` when the menu
// is the shipped exercises (no --tasks); none without a trainee, with --course none, or
// without a menu.
std::optional<records::Course> menu_course(const PlayArgs& a, bool menu) {
  if (!menu || a.trainee.empty() || a.course == "none" || (a.course.empty() && !a.tasks.empty())) return std::nullopt;
  const std::filesystem::path scripts = task::data_dir() / "scripts";
  return records::load_course(records::course_file(a.course.empty() ? "basics" : a.course, scripts), scripts);
}

// In a window with --records and no --trainee: the sign-in screen first, then the game as
// the trainee chosen or typed there (leaving the sign-in leaves the game).
int sign_in_then_play(const PlayArgs& a, view::Display& display) {
  std::vector<std::string> trainees = records::RecordsStore::open_for_writing(a.records).trainees();
  const auto name = sign_in_screen(display, trainees, std::chrono::milliseconds(16), a.lang);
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
  const std::optional<records::Course> course = menu_course(a, g.menu);
  if (course) {
    for (const auto& step : course->steps) g.tasks.push_back(step.task_path);
  } else if (g.menu) {
    g.tasks = tasks_in(a.tasks.empty() ? task::data_dir() / "scripts" / "tasks" : std::filesystem::path(a.tasks));
  }
  if (!a.task.empty()) {
    const std::filesystem::path task = std::filesystem::absolute(a.task).lexically_normal();
    auto same = [&](const std::filesystem::path& p) { return std::filesystem::absolute(p).lexically_normal() == task; };
    auto it = std::find_if(g.tasks.begin(), g.tasks.end(), same);
    if (it == g.tasks.end()) it = g.tasks.insert(g.tasks.begin(), a.task);
    g.first = static_cast<int>(it - g.tasks.begin());
  }
  g.settings = instructor_settings(a);
  g.input = chosen_input(a, &display);
  g.seed = a.seed;
  g.language = a.lang;
  g.log = &std::cerr;
  std::unique_ptr<TaskWatch> watch;
  if (a.watch && g.menu) {
    // The menu's folder: a save of the exercise being played, or of a lib/ file, reloads it;
    // a save of another exercise is read when that one is chosen.
    const std::filesystem::path folder = g.tasks.empty() ? std::filesystem::path(a.tasks) : g.tasks.back().parent_path();
    watch = std::make_unique<TaskWatch>(folder, task::default_scripts_dir(folder / "any.lua"));
    g.saved = [&watch](const std::filesystem::path& playing) {
      if (!watch->wait(std::chrono::milliseconds(0))) return false;
      std::error_code ec;
      return watch->changed_lib() || std::filesystem::equivalent(watch->changed(), playing, ec);
    };
  } else if (a.watch) {
    watch = std::make_unique<TaskWatch>(a.task, task::default_scripts_dir(a.task));
    g.saved = [&watch](const std::filesystem::path&) { return watch->wait(std::chrono::milliseconds(0)); };
  }
  const auto store = open_records(a);
  Recording recording;
  g.on_start = [&](task::Session& s) { recording = start_recording(a, s, course ? course->name : std::string()); };
  g.on_pause = [&](task::Session&, double seconds) {
    if (recording.replay) recording.replay->record_pause(seconds);
  };
  g.on_pose_age = [&](task::Session&, double ms) {
    if (recording.replay) recording.replay->record_pose_age(ms);
  };
  int code = 0;
  std::optional<records::Attempt> recorded;  // the attempt just added, for the result screen
  SessionTouch touch([&display](const Rumble& r) { return display.rumble(r.low, r.high, r.ms); }, !a.no_rumble);
  g.on_end = [&](task::Session& s, const PlayOutcome& out) {
    recorded.reset();
    code = finish_session(a, s, out, recording, store.get(), key ? &*key : nullptr, &recorded, touch.stats_json());
  };
  if (store) g.menu_stats = [&](const std::filesystem::path& task) { return menu_stats(*store, a.trainee, task, a.lang); };
  if (store) {
    g.attempts_at = [&](const std::filesystem::path& task) {
      records::AttemptFilter f;
      f.trainee = a.trainee;
      f.task = task.filename().string();
      return static_cast<int>(store->attempts(f).size());
    };
  }
  if (store && course) {
    g.course = [&] {
      const records::CourseStanding standing = records::course_standing(*store, *course, a.trainee);
      return course_menu(*course, &standing);
    };
  }
  g.history = [&]() -> std::optional<AttemptHistory> {
    if (!store || !recorded) return std::nullopt;
    return attempt_history(*store, *recorded);
  };
  SessionSound sound(SoundOptions{a.audio_out, !a.mute, a.seed});
  g.on_start = [&, recorder = g.on_start](task::Session& s) {
    sound.start();
    touch.start();
    recorder(s);
  };
  g.on_frame = [&](const task::Session& s) {
    sound.frame(s.world());
    touch.frame(s);
  };
  const auto last = run_game(g, display);
  sound.finish();
  // A trainee leaving the menu ends a game, not a failed test; one exercise keeps play's codes.
  return g.menu || !last ? 0 : code;
}

// The session of a play without the game's screens: TASK, the seed, the language, print()
// to the terminal.
task::SessionOptions headless_options(const PlayArgs& a) {
  task::SessionOptions opts;
  opts.task = a.task;
  opts.seed = a.seed;
  opts.language = a.lang;
  print_to_terminal(opts);
  return opts;
}

// Set by SIGINT / SIGTERM while --watch waits: the watch ends cleanly, exit 0.
volatile std::sig_atomic_t watch_stop = 0;
extern "C" void stop_watching(int) { watch_stop = 1; }

// One play of --watch: its result on stdout (the report, or one JSON line), or the task's
// file:line: message on stderr (and as {"error": ...} with --json); never thrown, so the watch
// goes on to the next save.
void play_once_for_watch(const PlayArgs& a, view::Display* display) {
  try {
    task::Session session(headless_options(a));
    session.set_input(make_input(a.input.empty() ? "demo" : a.input, session, display));
    const PlayOutcome out = run_session(session, display, a.frames);
    if (a.json) std::cout << task::session_json(session, out.score, out.frames).dump() << "\n";
    else std::cout << task::session_report(session, out.score, out.frames);
  } catch (const script::ScriptError& e) {
    std::cerr << e.what() << "\n";
    if (a.json)
      std::cout << nlohmann::json{{"error", {{"file", e.file()}, {"line", e.line()}, {"message", script::format_script_error("", 0, e.message(), e.context())}}}}.dump() << "\n";
  } catch (const InputError& e) {
    std::cerr << "pourlab: " << e.what() << "\n";
    if (a.json) std::cout << nlohmann::json{{"error", {{"file", nullptr}, {"line", nullptr}, {"message", e.what()}}}}.dump() << "\n";
  }
  std::cout << std::flush;
}

// Headless --watch: plays at once and again on every save of the task or of a lib/ file,
// with the same seed, until SIGINT / SIGTERM or --watch-count plays.
int watch_headless(const PlayArgs& a, view::Display* display) {
  TaskWatch watch(a.task, task::default_scripts_dir(a.task));
  struct sigaction stop {};
  stop.sa_handler = stop_watching;  // no SA_RESTART: the wait's poll returns at once
  sigemptyset(&stop.sa_mask);
  struct sigaction old_int {}, old_term {};
  sigaction(SIGINT, &stop, &old_int);
  sigaction(SIGTERM, &stop, &old_term);
  watch_stop = 0;
  long plays = 0;
  play_once_for_watch(a, display);
  ++plays;
  while (watch_stop == 0 && (a.watch_count == 0 || plays < a.watch_count)) {
    if (!watch.wait(std::chrono::milliseconds(200))) {
      if (!watch.gone()) continue;
      std::cerr << "pourlab: the folder of " << quote(a.task, 200)
                << " was removed or moved: nothing left to watch, the watch stops\n";
      sigaction(SIGINT, &old_int, nullptr);
      sigaction(SIGTERM, &old_term, nullptr);
      return 1;
    }
    std::cerr << "pourlab: " << quote(watch.changed(), 200) << " saved: playing again\n";
    play_once_for_watch(a, display);
    ++plays;
  }
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  return 0;
}

int run_play(const PlayArgs& a) {
  (void)instructor_settings(a);  // a bad --settings file is refused before anything opens
  std::unique_ptr<view::Display> display;
  // The demo plays headless unless a window or pictures are asked for; every other
  // input needs the window's events or a device, and a window when there is a display.
  // Without --input that is the demo's rule; a window, once open, defaults to the mouse.
  const std::string input = a.input.empty() ? "demo" : a.input;
  const bool needs_window = input == "mouse" || input == "gamepad" || input == "gyro" || a.menu || a.task.empty();
  if (needs_window || a.display.mode == view::DisplayMode::window || a.display.wants_pictures() ||
      (a.display.mode == view::DisplayMode::automatic && input != "demo" && input.rfind("replay:", 0) != 0))
    display = view::Display::open(a.display);
  if (display && display->describe() == "window" && a.frames == 0)
    return a.trainee.empty() && !a.records.empty() ? sign_in_then_play(a, *display) : run_windowed_game(a, *display);
  if (a.task.empty() || a.menu)
    throw InputError("play: the menu needs a window (a display, or --display window); "
                     "give a TASK to play headless");
  if (a.watch) return watch_headless(a, display.get());
  const auto store = open_records(a);
  const auto key = signing_key(a);
  task::Session session(headless_options(a));
  session.set_input(make_input(chosen_input(a, display.get()), session, display.get()));
  const Recording recording = start_recording(a, session);
  // The sound: a WAV with --audio-out; in a window the device too, unless --mute.
  const auto sound = session_sound_for(a.audio_out, display && display->describe() == "window", a.mute, a.seed);
  view::Display* shown = display.get();
  SessionTouch touch([shown](const Rumble& r) { return shown && shown->rumble(r.low, r.high, r.ms); }, !a.no_rumble);
  const PlayOutcome out = run_session(session, display.get(), a.frames, [&sound, &touch](const task::Session& s) {
    if (sound) sound->frame(s.world());
    touch.frame(s);
  });
  if (sound) sound->finish();
  return finish_session(a, session, out, recording, store.get(), key ? &*key : nullptr, nullptr, touch.stats_json());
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
                  "trainee), mouse, gamepad, gyro (a motion-sensing gamepad held like a cup; the window), tracker:PORT (the serial tracker), opentrack[:PORT] (opentrack's "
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
                  "Record the session as a replay FILE (docs/replay-format.md; play it with pourlab replay FILE), or "
                  "with an existing DIR (or one ending in /) every attempt, restarts included, as "
                  "DIR/UTCTIME-TASK.replay");
  cmd->add_option("--trainee", args->trainee,
                  "Record the attempt in the training records under this trainee's name (any Unicode, at most 200 "
                  "characters; docs/records.md)");
  cmd->add_option("--records", args->records,
                  "The records database (default $POURLAB_RECORDS, else $XDG_DATA_HOME/pourlab/records.sqlite, else "
                  "~/.local/share/pourlab/records.sqlite); in a window without --trainee, a sign-in screen asks who "
                  "is training");
  cmd->add_option("--course", args->course,
                  "In a window with a trainee: the menu is this course (a name under scripts/courses/ or a file), in "
                  "order, passed exercises ticked and the ones after the next unpassed one locked (default: basics "
                  "for the shipped exercises; none: the plain folder)");
  cmd->add_option("--settings", args->settings,
                  "The instructor's settings, a JSON object: {\"hide_volumes\": true, \"allow_pause\": false, "
                  "\"max_attempts\": 3} (docs/rendering.md, \"Instructor settings\"); the flags below win over it");
  cmd->add_flag("--hide-volumes", args->hide_volumes, "In a window: the HUD shows no exact volume, only the marks");
  cmd->add_flag("--no-pause", args->no_pause, "In a window: space does not pause an exercise");
  add_whole_option(*cmd, "--max-attempts", args->max_attempts,
                   "In a window: attempts per exercise (with --trainee, counting the recorded ones; 0 = no limit)", 0,
                   kMaxAttemptsLimit);
  cmd->add_flag("--watch", args->watch,
                "Play again whenever the task file, or a file of the scripts' lib/, is saved (same seed); headless, "
                "print each result (or the file:line: message of a broken save); ends on SIGINT / SIGTERM. In the "
                "menu: the exercise being played reloads when it (or lib/) is saved");
  add_whole_option(*cmd, "--watch-count", args->watch_count, "With --watch: end after N plays (0 = never)", 0, kMaxFrames);
  cmd->add_option("--lang", args->lang,
                  "The language of the game's words and of the tasks' tables of languages: en or ja (a task may "
                  "give others); default from LC_ALL, LC_MESSAGES or LANG (ja_JP.UTF-8: ja), else en");
  add_sound_options(*cmd, args->audio_out, args->mute);
  cmd->add_flag("--no-rumble", args->no_rumble,
                "With a gamepad: no rumble (by default a pulse for each caught burst, a low rumble while pouring; "
                "docs/rendering.md, \"Touch\")");
  view::add_display_options(*cmd, args->display);
  add_stereo_options(*cmd, args->stereo);
  cmd->callback([args, &selected] {
    selected.run = [args] {
      PlayArgs a = *args;
      a.display.stereo = resolve_stereo(a.stereo, task::data_dir().string());
      if (a.stereo.head_station != 0) {
        // The head rides on the cup's tracker as its second station (tracker:PORT,head=N).
        if (a.input.rfind("tracker:", 0) != 0)
          throw InputError("play: --head-station needs --input tracker:PORT (the head's receiver is a second "
                           "station of the cup's tracker)");
        a.input += ",head=" + std::to_string(a.stereo.head_station);
      }
      if (a.lang.empty()) a.lang = view::language_from_environment();
      if (a.watch && (!a.record.empty() || !a.trainee.empty() || !a.records.empty()))
        throw InputError("play: --watch is for authors: it records nothing (no --record, --trainee or --records)");
      if (a.watch_count > 0 && !a.watch) throw InputError("play: --watch-count needs --watch");
      if (!a.audio_out.empty() && a.watch) throw InputError("play: --audio-out writes one session's sound: not with --watch");
      if (!a.audio_out.empty()) audio::check_wav_path(a.audio_out, "--audio-out");
      if (!script::is_language_code(a.lang))
        throw InputError("play: --lang " + quote(a.lang) + " is not a language code (two or three lowercase letters: en, ja)");
      if (!a.task.empty()) a.task = task::resolve_task(a.task).string();  // "catch": the shipped exercise
      return run_play(a);
    };
    selected.json = &args->json;
  });
}

}  // namespace pourlab::app
