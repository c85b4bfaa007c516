#pragma once
// The game in a window: a menu of exercises, a session that can be paused (space),
// restarted (r) and left (esc), its result on screen until the trainee goes on, and a
// script's error on screen -- after which the game goes back to the menu rather than end
// (issue 4: "the game shows it on screen and goes on"). Headless runs and `--frames` runs
// keep the plain loop of support_play.hpp: nobody is there to press a key.
//
//   menu --Enter--> start card --space/Enter/click--> play --time limit / scene:finish / esc--> result
//    |  esc: leave     |  esc: back to the menu           |  r: play again from the start    |
//    |                 |                                  |  esc: stop it, scored, abandoned |
//    |                 |                                  |  c (tracker input): calibrate    |
//    |                 |                                  +--a script's error--> error --Enter / esc--> menu
//   result --Enter / esc--> menu;  r: play again (its start card)
//
// Without a menu (`pourlab play TASK` in a window) the same screens run, and leaving the
// start card, the result or the error leaves the game. Closing the window leaves from any
// screen. Every screen lists its keys along the bottom edge (Overlay::keys).
#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "app/course_menu.hpp"
#include "app/instructor_settings.hpp"
#include "app/screen_cards.hpp"
#include "app/support_play.hpp"

namespace pourlab::app {

struct GameOptions {
  std::vector<std::filesystem::path> tasks;  // the menu's exercises, in order
  bool menu = true;           // false: there is no menu to go back to (see above)
  int first = -1;             // index into tasks to play at once; -1 = start in the menu
  std::string input = "mouse";  // as --input, made anew for every session
  std::uint64_t seed = 1;
  std::filesystem::path scripts_dir;  // empty = the task's default (SessionOptions)
  /// The language of the game's words and of the tasks' tables of languages (--lang).
  std::string language = "en";
  /// The menu, result and error screens step nothing: one frame per this is plenty (a
  /// window that paces itself, --max-fps, waits in present() instead).
  std::chrono::milliseconds screen_frame{16};
  /// Where the in-game tracker calibration (c, with a tracker:PORT input) is saved; empty =
  /// the user's file (tracker::user_calibration_path), which the tracker input loads.
  std::string calibration_path;
  /// Called with every session made, after its input is set (the recorder hooks here).
  std::function<void(task::Session&)> on_start;
  /// Called once per session that ended (finished, left with esc, or abandoned by r during
  /// play: each is its own attempt) with its outcome; not for one a script error stopped.
  std::function<void(task::Session&, const PlayOutcome&)> on_end;
  /// Called when a pause (space) of a session ends -- unpaused, or the session ended in it --
  /// with its wall-clock length; the recorder keeps it in the replay (docs/replay-format.md).
  std::function<void(task::Session&, double seconds)> on_pause;
  /// Called after each frame of play whose pose came from a live pose input (tracker:PORT,
  /// opentrack) with that pose's age at the swap, ms: the record's age when the step took it
  /// plus the time to the swap; the recorder keeps it (docs/replay-format.md, "Pose ages").
  std::function<void(task::Session&, double ms)> on_pose_age;
  /// Called after each frame of play (paused ones too: no time passed), for the sound.
  std::function<void(const task::Session&)> on_frame;
  /// With training records: called after on_end for what the result screen shows of the
  /// trainee's history (the pour curve, the previous best); unset or nullopt = nothing.
  std::function<std::optional<AttemptHistory>()> history;
  /// With training records and a trainee: the menu card's line for an exercise ("best 82 /
  /// 100 in 3 attempts"); unset = none.
  std::function<std::string(const std::filesystem::path&)> menu_stats;
  /// With a course and a signed-in trainee: one entry per task (in `tasks`' order) for the
  /// menu, asked for each time the menu shows (an attempt may have passed a step); its stats
  /// replace menu_stats, a locked entry shows why instead of starting. Unset = a plain folder.
  std::function<std::vector<CourseMenuEntry>()> course;
  /// The instructor's settings (app/instructor_settings.hpp): volumes hidden on the HUD, no
  /// pause, attempts per exercise.
  InstructorSettings settings;
  /// With records: the trainee's recorded attempts at a task (for settings.max_attempts);
  /// unset = the attempts of this game only.
  std::function<int(const std::filesystem::path&)> attempts_at;
  /// With --watch: true when the exercise being played (its file is the argument) or a lib/
  /// file was saved since the last call. The game then loads it again at once with the same
  /// seed, from play, its result or its error screen, without the start card ("reload");
  /// unset = never.
  std::function<bool(const std::filesystem::path& playing)> saved;
  /// One line per thing that happened ("menu", "play scripts/tasks/catch.lua", "card" (the
  /// start card), "go" (the exercise runs), "result 100 passed", "locked TASK" (a locked exercise chosen), "no attempts left TASK", "pause", "error scripts/x.lua:3:
  /// ...", "quit"): for the terminal and for tests.
  std::ostream* log = nullptr;
};

/// Runs the game until the trainee leaves it. Returns the outcome of the last session that
/// ended (nullopt when none did). Throws nothing for a bad task: its error is a screen.
std::optional<PlayOutcome> run_game(const GameOptions& options, view::Display& display);

/// The exercises of a folder: its *.lua files, sorted by name.
std::vector<std::filesystem::path> tasks_in(const std::filesystem::path& folder);

}  // namespace pourlab::app
