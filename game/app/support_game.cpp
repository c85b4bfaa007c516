// The game in a window (support_game.hpp): one small state machine over the Display, so
// the same code runs in a window and under the tests' scripted display.
#include "app/support_game.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <sstream>
#include <thread>

#include "core/errors.hpp"
#include "core/text_quote.hpp"
#include "liquid/liquid.hpp"
#include "script/script_error.hpp"
#include "task/calibration_step.hpp"
#include "task/input_tracker.hpp"
#include "task/session_result.hpp"
#include "tracker/opentrack.hpp"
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
      hud.menu_heading = "Choose an exercise";
      for (std::size_t i = 0; i < entries_.size(); ++i) {
        render::MenuItem item;
        item.title = entries_[i].title;
        item.brief = entries_[i].error.empty() ? entries_[i].brief : "This task does not load: Enter shows why.";
        item.chosen = static_cast<int>(i) == chosen_;
        item.broken = !entries_[i].error.empty();
        if (o_.menu_stats && entries_[i].error.empty()) item.stats = o_.menu_stats(entries_[i].file);
        hud.menu.push_back(std::move(item));
      }
      hud.screen = "menu";
      hud.keys = "up / down: choose   Enter: play   esc: quit   ?: controls";
      hud.input_kind = input_kind(o_.input);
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
      display_.begin_scene();
      // The start card before the input is made: a mouse dragged on the card does not move
      // the cup (the input starts from a still hand).
      if (!start_screen(*session)) return false;
      auto input = make_input(o_.input, *session, &display_);
      tracker_ = dynamic_cast<task::TrackerInput*>(input.get());
      session->set_input(std::move(input));
      if (o_.on_start) o_.on_start(*session);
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

  // The start card over the session's scene as set up, until space, Enter or a click (true)
  // or esc / closing the window (false: back to the menu, or the end without one).
  bool start_screen(const task::Session& s) {
    say("card");
    view::Overlay hud = overlay_for(s);
    hud.screen = "start";
    hud.input_kind = input_kind(o_.input);
    hud.card = start_card(s, hud.input_kind);
    hud.keys = std::string("space, Enter or click: start   esc: ") + (o_.menu ? "menu" : "quit") + "   ?: all controls";
    while (true) {
      const auto c = display_.present(s.world(), hud);
      if (c.quit || (c.back && !o_.menu)) left_ = true;
      if (c.quit || c.back) return false;
      if (c.pause_toggled || c.select || c.click) {
        say("go");
        return true;
      }
      std::this_thread::sleep_for(o_.screen_frame);
    }
  }

  // The session until it ends -- its time, the task, or esc (scored and marked abandoned) --
  // then its result screen. Returns true for "again".
  bool run_to_end(task::Session& s) {
    PlayOutcome out;
    WallClockFrames pace;
    bool paused = false;
    const std::string kind = input_kind(o_.input);
    const std::string keys = std::string("space: pause   r: start again   ") + (tracker_ ? "c: calibrate the tracker   " : "") +
                             "esc: stop and see the result   ?: controls   F3: details";
    while (!s.finished()) {
      auto hud = pace.frame(s, display_, paused);
      hud.input_kind = kind;
      hud.keys = keys;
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
    const std::optional<AttemptHistory> history = o_.history ? o_.history() : std::nullopt;
    char banner[64];
    std::snprintf(banner, sizeof banner, "%.0f / 100 %s", out.score.score, out.score.passed ? "passed" : "not passed");
    say(std::string("result ") + banner + (out.quit ? " (stopped)" : ""));
    if (left_) return false;  // the window closed: nobody is there to read the result
    return result_screen(s, out, banner, history ? &*history : nullptr);
  }

  bool result_screen(const task::Session& s, const PlayOutcome& out, const std::string& banner,
                     const AttemptHistory* history) {
    view::Overlay hud = overlay_for(s);
    hud.screen = "result";
    hud.score = banner;
    hud.input_kind = input_kind(o_.input);
    hud.card = result_card(s, out, history);
    // The developer's figures (frames, steps, ms per step, the ledger) only on F3.
    std::istringstream report(task::session_report(s, out.score, out.frames));
    for (std::string line; std::getline(report, line);)
      if (line.rfind("liquid:", 0) == 0 || line.find(" frames, ") != std::string::npos) hud.debug.push_back(line);
    const char* leave = o_.menu ? "menu" : "quit";
    hud.keys = std::string("Enter: ") + leave + "   r: play again   esc: " + leave + "   F3: details";
    while (true) {
      const auto c = display_.present(s.world(), hud);
      if (c.quit) left_ = true;
      if (c.restart) return true;
      if (c.quit || c.select || c.back) {
        if (!o_.menu) left_ = true;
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
      hud.screen = "calibrate";
      hud.keys = "Enter: measure this step   esc: cancel";
      const auto c = display_.present(s.world(), hud);
      if (c.quit) left_ = true;
      if (c.quit || c.back) {
        say("calibration cancelled");
        return;
      }
      if (c.select) step.confirm();
      if (step.phase() == task::CalibrationStep::Phase::done) {
        const auto device = tracker::is_opentrack_spec(tracker_->device().where()) ? tracker::Device::opentrack
                                                                                     : tracker::Device::isotrak;
        const std::string path = o_.calibration_path.empty() ? tracker::user_calibration_path(device) : o_.calibration_path;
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
    hud.screen = "error";
    hud.keys = o_.menu ? "Enter or esc: menu" : "Enter or esc: quit";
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
