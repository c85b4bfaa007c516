#include "app/support_play.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "core/errors.hpp"
#include "core/frame_pacer.hpp"
#include "core/text_quote.hpp"
#include "task/data_dir.hpp"
#include "task/input_replay.hpp"
#include "task/input_still.hpp"
#include "task/input_tracker.hpp"

namespace pourlab::app {

std::unique_ptr<task::PoseInput> make_input(const std::string& spec, task::Session& session, view::Display* display) {
  if (spec == "demo") return session.demo_input();
  if (spec == "still") return std::make_unique<task::StillInput>();
  if (spec == "mouse" || spec == "gamepad" || spec == "gyro") {
    if (display == nullptr)
      throw InputError("--input " + quote(spec) + ": needs a window (run with a display, or --display window)");
    return display->make_input(spec);
  }
  if (spec.rfind("replay:", 0) == 0 && spec.size() > 7) return task::ReplayInput::open(spec.substr(7));
  if (task::is_tracker_spec(spec)) return task::make_tracker_input(spec, "", task::data_dir().string());
  throw InputError("--input: invalid input " + quote(spec) +
                   ", expected one of: demo, still, mouse, gamepad, gyro, tracker:PORT, opentrack[:PORT], replay:FILE");
}

void print_to_terminal(task::SessionOptions& options) {
  options.print = [](std::string_view line) {
    std::fwrite(line.data(), 1, line.size(), stderr);
    std::fputc('\n', stderr);
  };
}

std::string input_kind(const std::string& spec) {
  if (spec.rfind("tracker:", 0) == 0) return "tracker";
  if (spec.rfind("opentrack", 0) == 0) return "opentrack";
  if (spec.rfind("replay:", 0) == 0) return "replay";
  return spec;
}

std::string default_input(const view::Display* display) {
  if (display == nullptr || display->describe() != "window") return "demo";
  if (const char* port = std::getenv("POURLAB_TRACKER"); port != nullptr && *port != '\0')
    return std::string("tracker:") + port;
  return display->preferred_input();
}

// The console overlay's height: enough for a few prints in a row, small beside the scene.
constexpr std::size_t kConsoleOverlayLines = 8;

view::Overlay overlay_for(const task::Session& s) {
  view::Overlay o;
  o.language = s.language();
  o.console = s.console().last(kConsoleOverlayLines);
  const auto& scene = s.scene();
  o.title = s.title();
  o.instruction = s.brief();
  o.set = s.set();
  o.bubble_level = s.bubble_level();
  o.time = s.time();
  o.time_limit = s.time_limit();
  const std::size_t first = scene.messages.size() > 4 ? scene.messages.size() - 4 : 0;
  o.messages.assign(scene.messages.begin() + static_cast<long>(first), scene.messages.end());
  o.lines = scene.hud;
  for (const auto& m : scene.marks) o.marks.push_back({m.vessel, m.volume_cc, m.label});
  for (const auto& g : scene.graduations) o.graduations.push_back({g.vessel, g.step_cc});
  for (const auto& p : scene.places) o.places.push_back({p.label, p.position, p.radius});
  o.held = scene.held;
  o.times.input = s.last_input_ms();
  o.times.simulation = s.last_sim_ms();
  o.times.script = s.last_script_ms();
  if (const auto* t = dynamic_cast<const task::TrackerInput*>(s.input())) o.times.pose_age = t->last_latency() * 1e3;
  o.input_message = s.input_message();
  const auto next = s.next_tap();
  o.next_tap = next.tap;
  o.next_tap_in = next.in;
  if (s.input() != nullptr) o.input_kind = input_kind(s.input()->name());
  if (s.input() != nullptr) o.head_offset = s.input()->head_offset();  // the head-coupled view
  o.task_controls = s.controls();
  return o;
}

view::Overlay WallClockFrames::frame(task::Session& session, const view::Display& display, bool paused) {
  const auto now = std::chrono::steady_clock::now();
  const double wall = std::chrono::duration<double>(now - last_).count();
  last_ = now;
  if (!paused && session.run_for(wall) == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  auto overlay = overlay_for(session);
  overlay.paused = paused;
  overlay.times.drawing = display.last_drawing_ms();
  return overlay;
}

// Headless, a frame is two fixed steps: 1/60 s of simulation.
constexpr double kHeadlessFramesPerSecond = 60;

PlayOutcome run_session(task::Session& session, view::Display* display, long max_frames,
                        const std::function<void(const task::Session&)>& on_frame) {
  PlayOutcome out;
  const bool drawing = display != nullptr && display->wants_frame();
  WallClockFrames pace;
  bool paused = false;
  // A live device (tracker:PORT, opentrack) streams in real time: headless, such a session
  // keeps to one frame per 1/60 s of wall time instead of asking for poses faster than they
  // come (it would run its frames out before the first record arrived). The same pacer as
  // the window's frame cap (view::Display, --max-fps).
  const bool live = session.input() != nullptr && task::is_tracker_spec(session.input()->name());
  FramePacer live_pace(!drawing && live ? kHeadlessFramesPerSecond : 0);
  while (!session.finished() && (max_frames <= 0 || out.frames < max_frames)) {
    if (!drawing) {
      session.run_steps(2);  // headless: 1/60 s of simulation per frame
      live_pace.wait();
    } else {
      display->wait_for_frame();  // the cap before the steps: the frame shows the freshest pose
      const auto c = display->present(session.world(), pace.frame(session, *display, paused));
      if (c.pause_toggled) paused = !paused;
      if (c.quit || c.back) {
        out.quit = true;
        session.end("quit");
        break;
      }
    }
    if (on_frame) on_frame(session);
    ++out.frames;
  }
  out.score = session.score();
  if (display != nullptr) {
    auto overlay = overlay_for(session);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.0f / 100 %s", out.score.score, out.score.passed ? "passed" : "not passed");
    overlay.score = buf;
    display->close(session.world(), overlay);
  }
  return out;
}

}  // namespace pourlab::app
