#pragma once
// Playing a session to its end, shared by `pourlab play` and `pourlab replay`: headless
// (a fixed two steps per frame, as fast as the machine goes, no sleeping) or through a
// display (steps due by the wall clock, drawing once per batch). Also the input names of
// --input and the HUD overlay of a session.
#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "task/input.hpp"
#include "task/session.hpp"
#include "task/task_score.hpp"
#include "view/view.hpp"

namespace pourlab::app {

struct PlayOutcome {
  task::TaskScore score;
  long frames = 0;
  bool quit = false;  // the trainee closed the window (esc) before the end
};

/// The input --input names: demo, still (the idle trainee), mouse, gamepad, tracker:PORT, replay:FILE. Throws
/// InputError naming the value and the choices otherwise (exit 2). `display` may be null
/// (headless), in which case mouse and gamepad are refused with a clear message.
std::unique_ptr<task::PoseInput> make_input(const std::string& spec, task::Session& session, view::Display* display);

/// The input when --input names none. In a window: the tracker configured by
/// $POURLAB_TRACKER (its port, as tracker:PORT), else a plugged-in gamepad, else the mouse.
/// Without a window (`display` null or not a window): the task's demo, as headless runs and
/// replays always had.
std::string default_input(const view::Display* display);

/// "mouse", "gamepad", "tracker", "demo" or "replay" for an --input value (or an input's name).
std::string input_kind(const std::string& input_spec);

/// The task's print() goes to stderr ("file:line: text", capped: script_console.hpp).
void print_to_terminal(task::SessionOptions& options);

/// Runs the session until it finishes (time limit, scene:finish), the display quits, or
/// `max_frames` frames (0 = no cap) have run; then scores it. Headless when `display` is
/// null or draws nothing per frame: each frame is two fixed steps (1/60 s of simulation).
/// `on_frame`, when set, is called after each frame with the session (the sound listens there).
PlayOutcome run_session(task::Session& session, view::Display* display, long max_frames,
                        const std::function<void(const task::Session&)>& on_frame = {});

/// Paces a session in a window by the wall clock: each frame() runs the steps due since the
/// last (none while paused; a 1 ms nap when none was due, so a fast machine does not spin)
/// and returns the HUD of the frame.
class WallClockFrames {
 public:
  view::Overlay frame(task::Session& session, const view::Display& display, bool paused);

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

/// What the HUD shows for the session now (title, brief, time, the task's HUD lines and
/// messages, marks, the held vessel, the frame-time split).
view::Overlay overlay_for(const task::Session& session);

}  // namespace pourlab::app
