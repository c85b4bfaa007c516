// The game in a window (support_game.hpp): one small state machine over the Display, so
// the same code runs in a window and under the tests' scripted display.
#include "app/support_game.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

#include "core/errors.hpp"
#include "core/text_quote.hpp"
#include "liquid/liquid.hpp"
#include "script/script_error.hpp"
#include "task/calibration_step.hpp"
#include "task/input_tracker.hpp"
#include "task/session_result.hpp"
#include "tracker/tracker.hpp"

namespace pourlab::app {
namespace {


struct MenuEntry {
  std::filesystem::path file;
  std::string title;   // the task's title, or its file name when it does not load
  std::string brief;
  std::string error;   // why it does not load; empty when it does
  std::unique_ptr<task::Session> preview;  // its scene as set up, the menu's backdrop
};

class Game {
 public:
  Game(const GameOptions& o, view::Display& d) : o_(o), display_(d) {}

  std::optional<PlayOutcome> run() {
    if (o_.menu) load_menu();
    chosen_ = std::max(0, o_.first);
    int next = o_.first;
    while (!left_) {
      if (next < 0) next = menu();
      if (left_ || next < 0) break;
      const int again = play(next);
      // After a session: the same task again (r), or the menu (or the end without one).
      next = again ? next : (o_.menu ? -1 : -2);
      if (next == -2) break;
    }
    say("quit");
    return last_;
  }

 private:
  void say(const std::string& line) {
    if (o_.log != nullptr) *o_.log << line << std::endl;
  }

  task::SessionOptions session_options(const std::filesystem::path& file) const {
    task::SessionOptions s;
    s.task = file;
    s.seed = o_.seed;
    s.scripts_dir = o_.scripts_dir;
    print_to_terminal(s);
    return s;
  }

  void load_menu() {
    for (const auto& file : o_.tasks) {
      MenuEntry e;
      e.file = file;
      try {
        e.preview = std::make_unique<task::Session>(session_options(file));
        e.title = e.preview->title();
        e.brief = e.preview->brief();
      } catch (const std::exception& ex) {  // ScriptError or InputError: shown, not thrown
        e.title = file.filename().string() + " (does not load: Enter shows why)";
        e.error = ex.what();
      }
      entries_.push_back(std::move(e));
    }
  }

  // The menu until the trainee chooses (returns the index) or leaves (-1).
  int menu() {
    say("menu");
    if (entries_.empty()) {
      error_screen("no exercises to choose from: the menu's folder holds no .lua files");
      left_ = true;
      return -1;
    }
    int shown = -1;
    while (true) {
      const MenuEntry& e = entries_[static_cast<std::size_t>(chosen_)];
      if (shown != chosen_) display_.begin_scene();
      shown = chosen_;
      view::Overlay hud;
      hud.title = "Pourlab: choose an exercise";
      hud.instruction = e.error.empty() ? e.brief : "This task does not load.";
      hud.show_time = false;
      for (std::size_t i = 0; i < entries_.size(); ++i)
        hud.lines.push_back((static_cast<int>(i) == chosen_ ? "-> " : "    ") + entries_[i].title);
      hud.messages = {"up / down: choose   Enter: play   esc: leave"};
      const liquid::World& backdrop = e.preview ? e.preview->world() : blank_;
      const auto c = display_.present(backdrop, hud);
      if (c.quit || c.back) {
        left_ = true;
        return -1;
      }
      const int n = static_cast<int>(entries_.size());
      if (c.up) chosen_ = (chosen_ + n - 1) % n;
      if (c.down) chosen_ = (chosen_ + 1) % n;
      if (c.select) {  // on the entry chosen now: a key press may have moved it this frame
        const MenuEntry& picked = entries_[static_cast<std::size_t>(chosen_)];
        if (!picked.error.empty()) {
          say("error " + picked.error);
          error_screen(picked.error);
          if (left_) return -1;
          say("menu");
          continue;
        }
        return chosen_;
      }
      std::this_thread::sleep_for(o_.screen_frame);
    }
  }

  // Plays tasks[index] once; returns true when the trainee asked to play it again.
  bool play(int index) {
    const auto& file = o_.tasks[static_cast<std::size_t>(index)];
    say("play " + file.string());
    std::unique_ptr<task::Session> session;
    try {
      session = std::make_unique<task::Session>(session_options(file));
      auto input = make_input(o_.input, *session, &display_);
      tracker_ = dynamic_cast<task::TrackerInput*>(input.get());
      session->set_input(std::move(input));
      if (o_.on_start) o_.on_start(*session);
      display_.begin_scene();
      return run_to_end(*session);
    } catch (const script::ScriptError& e) {
      say(std::string("error ") + e.what());  // file:line: message, for the author too
      error_screen(e.what());
    } catch (const InputError& e) {
      say(std::string("error ") + e.what());
      error_screen(e.what());
    }
    return false;
  }

  // The session until it ends; then its result screen. Returns true for "again".
  bool run_to_end(task::Session& s) {
    PlayOutcome out;
    WallClockFrames pace;
    bool paused = false;
    while (!s.finished()) {
      auto hud = pace.frame(s, display_, paused);
      hud.messages.push_back(tracker_ ? "space: pause   r: start again   c: calibrate the tracker   esc: stop"
                                      : "space: pause   r: start again   esc: stop");
      const auto c = display_.present(s.world(), hud);
      ++out.frames;
      if (c.quit) left_ = true;
      if (c.quit || c.back) {
        out.quit = true;
        s.end("quit");
        break;
      }
      if (c.restart) {
        say("restart");
        return true;
      }
      if (c.pause_toggled) paused = !paused;
      if (c.calibrate) calibrate_screen(s);
      if (left_) {
        out.quit = true;
        s.end("quit");
        break;
      }
    }
    out.score = s.score();
    last_ = out;
    if (o_.on_end) o_.on_end(s, out);
    char banner[64];
    std::snprintf(banner, sizeof banner, "%.0f / 100 %s", out.score.score, out.score.passed ? "passed" : "not passed");
    say(std::string("result ") + banner + (out.quit ? " (stopped)" : ""));
    if (left_ || out.quit) return false;
    return result_screen(s, banner);
  }

  bool result_screen(const task::Session& s, const std::string& banner) {
    view::Overlay hud = overlay_for(s);
    hud.score = banner;
    hud.lines.clear();
    const std::string report = task::session_report(s, last_->score, last_->frames);
    for (auto& l : view::wrap_text(report, 80)) hud.lines.push_back(std::move(l));
    hud.messages = {std::string(o_.menu ? "Enter: the menu" : "Enter: leave") + "   r: play again   esc: leave"};
    while (true) {
      const auto c = display_.present(s.world(), hud);
      if (c.quit) left_ = true;
      if (c.restart) return true;
      if (c.quit || c.select || c.back) {
        if (c.back && !o_.menu) left_ = true;
        return false;
      }
      std::this_thread::sleep_for(o_.screen_frame);
    }
  }

  // The in-game calibration of the tracker (task::CalibrationStep) over the paused session:
  // Enter measures each step, esc cancels; the result is saved and used at once.
  void calibrate_screen(task::Session& s) {
    if (tracker_ == nullptr) {
      say("calibrate: only the tracker input (--input tracker:PORT) is calibrated");
      return;
    }
    say("calibrate");
    task::CalibrationStep::Options opts;
    opts.axes = tracker_->calibration().axes;
    task::CalibrationStep step(tracker_->device(), opts);
    while (true) {
      step.update();
      view::Overlay hud = overlay_for(s);
      hud.title = "Calibrating the tracker";
      hud.instruction = step.prompt();
      hud.show_time = false;
      hud.lines = {step.readout()};
      hud.messages = {"Enter: measure this step   esc: cancel"};
      const auto c = display_.present(s.world(), hud);
      if (c.quit) left_ = true;
      if (c.quit || c.back) {
        say("calibration cancelled");
        return;
      }
      if (c.select) step.confirm();
      if (step.phase() == task::CalibrationStep::Phase::done) {
        const std::string path = o_.calibration_path.empty() ? tracker::user_calibration_path() : o_.calibration_path;
        try {
          tracker::save_calibration(step.result(), path);
          say("calibrated " + path + ": " + step.prompt());
        } catch (const InputError& e) {  // the file could not be written: still use it now
          say(std::string("calibrated, not saved: ") + e.what());
        }
        tracker_->set_calibration(step.result());
        return;
      }
      std::this_thread::sleep_for(o_.screen_frame);
    }
  }

  // A script's (or an input's) error on screen until Enter or esc.
  void error_screen(const std::string& message) {
    display_.begin_scene();
    view::Overlay hud;
    hud.title = "The exercise stopped: an error in its script";
    hud.instruction = "Give this message to the exercise's author; the game goes on.";
    hud.show_time = false;
    hud.lines = view::wrap_text(message, 80);
    hud.messages = {o_.menu ? "Enter or esc: back to the menu" : "Enter or esc: leave"};
    while (true) {
      const auto c = display_.present(blank_, hud);
      if (c.quit) left_ = true;
      if (c.quit || c.select || c.back) {
        if (!o_.menu) left_ = true;
        display_.begin_scene();
        return;
      }
      std::this_thread::sleep_for(o_.screen_frame);
    }
  }

  const GameOptions& o_;
  view::Display& display_;
  std::vector<MenuEntry> entries_;
  int chosen_ = 0;
  bool left_ = false;
  std::optional<PlayOutcome> last_;
  task::TrackerInput* tracker_ = nullptr;  // the session's input when it is the tracker
  liquid::World blank_;
};

}  // namespace

std::optional<PlayOutcome> run_game(const GameOptions& options, view::Display& display) {
  return Game(options, display).run();
}

std::vector<std::filesystem::path> tasks_in(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec))
    if (e.is_regular_file() && e.path().extension() == ".lua") out.push_back(e.path());
  if (ec) throw InputError("--tasks " + quote(folder.string(), 200) + ": " + ec.message());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace pourlab::app
