#pragma once
// A session: one task being played. It owns the world (inside the scene binding), the
// loaded task and the input, and runs the loop of docs/architecture.md ("One frame"), one
// simulation step at a time:
//
//   for each step due this frame (at most the world's catch-up cap):
//     sample = input.sample(t + dt, current pose)     -- the ONE point every pose passes:
//     step_hook(step, sample)                          --   recording (issue 7) hooks here
//     invalid sample (tracker lost): pause, no step
//     world.set_pose(held, sample.pose); the task's controls take the sample's values;
//     vessels moving by move_to take their pose; taps follow their schedules; world.step()
//     event handlers (on_caught, ...) for the step's events, then update(scene, dt)
//   the time limit or scene:finish() ends the session; score(scene) scores it.
//
// The task sees every step (update's dt is the fixed step, 1/120 s by default), never a
// frame, so a session's result does not depend on the frame rate: a window at 37 frames/s
// and a headless run at full speed, given the same samples, reach the same state hash and
// the same score. That is what makes replays exact.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "script/sandbox.hpp"
#include "script/script_console.hpp"
#include "script/wrap_scene.hpp"
#include "task/input.hpp"
#include "task/task_score.hpp"

namespace pourlab::task {

class TaskScript;

struct SessionOptions {
  std::filesystem::path task;         // the task file
  /// The folder holding tasks/ and lib/ (require loads lib/NAME.lua). Empty: the task's
  /// grandparent when the task lies in a tasks/ folder, else DATA/scripts (task/data_dir.hpp).
  std::filesystem::path scripts_dir;
  std::uint64_t seed = 1;             // the world's generator, and math.random's
  script::Limits limits{};
  /// Where print() in the script goes (one line per call, "file:line: text", capped per
  /// session: script_console.hpp). Empty: only kept for console().
  std::function<void(std::string_view)> print;
  /// The language the task's words are shown in where it gives a table of languages
  /// ({en = ..., ja = ...}: script/language_text.hpp); English where it gives none for it.
  std::string language = "en";
};

/// The scripts folder a task uses when SessionOptions::scripts_dir is empty: the task's
/// grandparent when the task lies in a tasks/ folder, else DATA/scripts.
std::filesystem::path default_scripts_dir(const std::filesystem::path& task);

/// Called for every input sample, valid or not, in order; `step` is the index of the
/// simulation step the sample is for (unchanged across invalid samples).
using StepHook = std::function<void(long step, const InputSample& sample)>;

class Session {
 public:
  /// Loads the task and runs setup(scene); the world then holds the scene. Throws
  /// ScriptError (a bad task) or InputError (a missing file).
  explicit Session(SessionOptions options);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // --- what is being played ---------------------------------------------------------------
  const std::string& task_file() const;   // chunk name, e.g. scripts/tasks/catch.lua
  const std::filesystem::path& task_path() const;
  std::uint64_t task_hash() const;        // FNV-1a 64 of the task file's bytes
  std::uint64_t seed() const { return options_.seed; }
  const std::string& title() const;
  const std::string& language() const { return options_.language; }
  const std::string& brief() const;
  /// The task's `pass_rule`, what it takes to pass in words; empty when the task gives none.
  const std::string& pass_rule() const;
  /// The task's scene set ("lab", "kitchen"; empty: the bare floor): drawing only.
  const std::string& set() const;
  /// The task's `bubble_level`: the HUD shows the held vessel's bubble level (drawing only).
  bool bubble_level() const;
  double time_limit() const;
  bool has_demo() const;

  const liquid::World& world() const;
  /// What the task printed (the newest lines, for the window's console overlay).
  const script::ScriptConsole& console() const;
  const script::SceneBinding& scene() const { return scene_; }

  // --- input and recording -------------------------------------------------------------
  /// The task's demo as an input (throws ScriptError when the task has none).
  std::unique_ptr<PoseInput> demo_input();
  /// Who moves the held vessel. Default: none (the vessel stays where setup put it).
  /// The input is told the task's controls (PoseInput::declare_controls).
  void set_input(std::unique_ptr<PoseInput> input);
  /// The task's declared controls, in the order samples carry them (sorted by name).
  std::vector<ControlDecl> controls() const;
  const PoseInput* input() const { return input_.get(); }
  void set_step_hook(StepHook hook) { hook_ = std::move(hook); }

  // --- running ----------------------------------------------------------------------------
  /// Runs `slots` step slots (each samples the input once; an invalid sample pauses instead
  /// of stepping). Stops early when the session finishes. Returns the steps taken.
  int run_steps(int slots);
  /// Runs the steps due after `wall_dt` seconds of wall time (at most the world's catch-up
  /// cap; the rest of a hitch is dropped, not owed), for a window.
  int run_for(double wall_dt);
  bool finished() const { return !finish_reason_.empty(); }
  /// "time" (time limit), "task" (scene:finish), "frames" / "quit" (from end()).
  const std::string& finish_reason() const { return finish_reason_; }
  /// Ends the session now (calls on_finished once); no-op when already finished.
  void end(const std::string& reason);
  /// Calls score(scene) (ends the session with "frames" first if it is still running).
  TaskScore score();

  // --- what the trainee sees --------------------------------------------------------------
  double time() const;
  /// The tap that runs next by the task's schedules, and in how long (tap -1: none left).
  script::NextTap next_tap() const { return script::next_tap(scene_.schedules, time()); }
  long steps() const { return steps_; }
  /// The message of the last invalid sample while the input is invalid, else empty.
  const std::string& input_message() const { return input_message_; }
  /// Mean wall time of one world step, and of the script's work per step (ms).
  double sim_ms_per_step() const;
  double script_ms_per_step() const;
  /// Wall time of the last run_* call's parts (ms), for the HUD's frame-time split.
  double last_input_ms() const { return last_input_ms_; }
  double last_sim_ms() const { return last_sim_ms_; }
  double last_script_ms() const { return last_script_ms_; }

 private:
  bool one_slot();
  /// The sample's controls made what the task declared: one value each, analog in 0..1,
  /// a button 0 or 1 (a source giving fewer leaves 0). Throws InputError on a non-finite one.
  void normalise_controls(InputSample& sample) const;
  /// The vessels moving by move_to take their pose for time t; finished moves are dropped.
  void advance_moves(double t);
  void dispatch_events();
  void check_finished();

  SessionOptions options_;
  script::SceneBinding scene_;          // declared before the script: outlives the Lua state
  std::unique_ptr<TaskScript> script_;
  std::string task_file_;
  std::uint64_t task_hash_ = 0;
  std::unique_ptr<PoseInput> input_;
  StepHook hook_;
  std::string finish_reason_;
  std::string input_message_;
  long steps_ = 0;
  double owed_ = 0;                     // wall time not yet stepped (run_for)
  double sim_ms_total_ = 0, script_ms_total_ = 0;
  double last_input_ms_ = 0, last_sim_ms_ = 0, last_script_ms_ = 0;
};

}  // namespace pourlab::task
