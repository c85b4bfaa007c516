#pragma once
// A task file loaded into the sandbox: the table it returned, checked against the task API
// (scripts/README.md), and the calls into it -- setup, update, the event handlers, score and
// demo. Every call runs under the sandbox's budgets; every failure is a ScriptError naming the
// file and line ("scripts/tasks/x.lua:12: ... in update()"), so the command line exits 2 and
// the game shows it on screen.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "geometry/geometry.hpp"
#include "script/lua_ref.hpp"
#include "script/script_console.hpp"
#include "script/sandbox.hpp"
#include "script/wrap_scene.hpp"
#include "task/task_score.hpp"

namespace pourlab::task {

/// The task file itself: where it is, the name messages use, and its bytes' hash (replays
/// store it to tell whether the task changed).
struct TaskSource {
  std::filesystem::path path;
  std::string chunk_name;      // "scripts/tasks/catch.lua" (relative to the scripts folder's parent)
  std::string text;
  std::uint64_t hash = 0;      // FNV-1a 64 of the bytes
};
/// Reads the file; throws InputError ("x.lua: cannot read the task file: ...") otherwise.
TaskSource read_task_source(const std::filesystem::path& path, const std::filesystem::path& scripts_dir);

/// The event handlers a task may define: on_caught, on_poured, on_spilled, on_overflowed,
/// on_dipped, on_undipped, on_inflow, on_submerged, on_drained, on_finished.
const std::vector<std::string>& handler_names();

/// A single event as the handler receives it.
struct TaskEvent {
  std::string type;    // "caught", ..., "finished"
  std::string vessel;  // empty when the event has none (spilled, drained, finished)
  std::string other;   // the vessel dipped into (dipped, undipped, inflow, submerged)
  double volume_cc = 0;
  double time = 0;
  std::string reason;  // finished: "time", "frames", "task", "quit"
};

class TaskScript {
 public:
  /// Runs the file in a new sandbox and checks the returned table (title, brief,
  /// time_limit, setup, score, and the types of update, demo and on_*). `scene` must outlive
  /// this object; math.random draws from `random_bits`. print() goes through console():
  /// `options.print` receives its capped lines.
  TaskScript(const TaskSource& source, script::SandboxOptions options, script::SceneBinding& scene);
  ~TaskScript();
  TaskScript(const TaskScript&) = delete;
  TaskScript& operator=(const TaskScript&) = delete;

  const std::string& title() const { return title_; }
  const std::string& brief() const { return brief_; }
  const std::string& pass_rule() const { return pass_rule_; }  // empty: the task gives none
  /// The scene set the exercise is drawn in ("lab", "kitchen"); empty: the bare floor.
  const std::string& set() const { return set_; }
  /// The task's `bubble_level`: the HUD shows the held vessel's bubble level (default false).
  bool bubble_level() const { return bubble_level_; }
  double time_limit() const { return time_limit_; }
  bool has_demo() const { return has_demo_; }
  bool has_handler(const std::string& type) const;
  const std::string& file() const { return file_; }

  void setup();
  void update(double dt);
  void event(const TaskEvent& e);
  /// Calls score(scene) and checks what it returned (a table; score a number in 0..100;
  /// passed a boolean; breakdown a list of items) -- ScriptError(task_api) otherwise.
  TaskScore score();
  /// The demo's pose at time t (degrees in Lua, radians here); x, y, z required. With
  /// `controls`, the pose's optional `controls = {valve = 0.2, drop = true}` fills it, in
  /// the order of the task's declared controls (undeclared names are an error).
  geometry::Pose demo(double t, std::vector<double>* controls = nullptr);

  script::Sandbox& sandbox() { return *box_; }
  /// What print() and warn() wrote this session, capped (script_console.hpp).
  const script::ScriptConsole& console() const { return *console_; }

 private:
  /// Every key of the task table is one the runtime knows (a "did you mean" otherwise);
  /// collects the handlers the task defines.
  void check_keys();
  void read_set();
  void read_bubble_level();
  /// The task's `controls` table into the scene's declared controls (sorted by name).
  void read_controls();
  /// The demo pose's `controls` (the table at stack index `pose`) into `out`.
  void demo_controls(int pose, std::vector<double>& out, std::string& problem);
  /// Pushes the task's field `name` (raw get: no metamethods). Stack: +1.
  void push_field(const char* name);
  bool push_optional_field(const char* key, int type, const char* what);
  /// "file:line" of the function in field `name` (where it was defined), for task-API errors.
  int line_of(const char* name);
  [[noreturn]] void api_error(const char* function, const std::string& message);

  std::string file_;
  script::SceneBinding& scene_;
  std::unique_ptr<script::ScriptConsole> console_;  // before box_: the sandbox prints into it
  std::unique_ptr<script::Sandbox> box_;
  script::LuaRef task_;         // the task table (released before the sandbox closes)
  script::LuaRef scene_value_;  // the `scene` value every callback receives
  std::string title_, brief_, pass_rule_, set_;
  double time_limit_ = 0;
  bool has_demo_ = false;
  bool bubble_level_ = false;
  bool has_update_ = false;
  std::vector<std::string> handlers_;  // the on_* the task defines, without "on_"
};

}  // namespace pourlab::task
