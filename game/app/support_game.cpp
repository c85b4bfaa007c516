// The game in a window (support_game.hpp): one small state machine over the Display, so
// the same code runs in a window and under the tests' scripted display.
#include "app/support_game.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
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
#include "view/ui_words.hpp"

namespace pourlab::app {
namespace {

using view::tr;
using view::Word;


struct MenuEntry {
  std::filesystem::path file;
  std::string title;   // the task's title, or its file name when it does not load
  std::string brief;
  std::string error;   // why it does not load; empty when it does
  std::unique_ptr<task::Session> preview;  // its scene as set up, the menu's backdrop
  std::shared_ptr<const render::Image> picture;  // that scene on its card; null headless
};

// A menu card's picture, 16:9 like the window: the size it is shown at in a 1280-wide
// window (the card lays it out at up to 150 px), so it is hardly scaled.
constexpr int kMenuPictureWidth = 160, kMenuPictureHeight = 90;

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
    s.language = o_.language;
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
        // Drawn once, when the menu is loaded: the scene as set up does not change.
        e.picture = display_.picture(e.preview->world(), overlay_for(*e.preview), kMenuPictureWidth, kMenuPictureHeight);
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
    const std::vector<CourseMenuEntry> course = o_.course ? o_.course() : std::vector<CourseMenuEntry>{};
    // The records are asked once per showing of the menu, not per card per frame.
    std::vector<std::string> stats(entries_.size());
    for (std::size_t i = course.size(); o_.menu_stats && i < entries_.size(); ++i)
      if (entries_[i].error.empty()) stats[i] = o_.menu_stats(entries_[i].file);
    while (true) {
      const MenuEntry& e = entries_[static_cast<std::size_t>(chosen_)];
      if (shown != chosen_) display_.begin_scene();
      shown = chosen_;
      view::Overlay hud;
      hud.language = o_.language;
      hud.title = tr(Word::menu_title, o_.language);
      hud.instruction = e.error.empty() ? e.brief : tr(Word::does_not_load, o_.language);
      hud.show_time = false;
      hud.menu_heading = tr(Word::choose_exercise, o_.language);
      for (std::size_t i = 0; i < entries_.size(); ++i) {
        render::MenuItem item;
        item.title = entries_[i].title;
        item.brief = entries_[i].error.empty() ? entries_[i].brief : tr(Word::does_not_load_why, o_.language);
        item.chosen = static_cast<int>(i) == chosen_;
        item.broken = !entries_[i].error.empty();
        item.picture = entries_[i].picture;
        if (i < course.size()) {
          item.stats = course[i].stats;
          item.passed = course[i].passed;
          item.locked = course[i].locked;
        } else {
          item.stats = stats[i];
        }
        hud.menu.push_back(std::move(item));
      }
      hud.screen = "menu";
      hud.keys = tr(Word::keys_menu, o_.language);
      hud.input_kind = input_kind(o_.input);
      if (e.preview) hud.set = e.preview->set();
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
          reloading_ = false;  // a save seen there reloads nothing: the menu lists what it loaded
          if (left_) return -1;
          say("menu");
          continue;
        }
        if (static_cast<std::size_t>(chosen_) < course.size() && course[static_cast<std::size_t>(chosen_)].locked) {
          say("locked " + picked.file.string());
          locked_screen(picked, locked_card(picked.title, course[static_cast<std::size_t>(chosen_)]));
          if (left_) return -1;
          say("menu");
          continue;
        }
        return chosen_;
      }
      nap();
    }
  }

  // A locked exercise of the course: the card says what to pass first, until Enter or esc.
  // (Also an exercise whose attempts are used up: settings.max_attempts.)
  void locked_screen(const std::string& title, const liquid::World& backdrop, render::Card card) {
    view::Overlay hud;
    hud.title = title;
    hud.show_time = false;
    hud.screen = "locked";
    hud.input_kind = input_kind(o_.input);
    hud.card = std::move(card);
    hud.language = o_.language;
    hud.keys = tr(o_.menu ? Word::keys_error_menu : Word::keys_error_quit, o_.language);
    while (true) {
      const auto c = display_.present(backdrop, hud);
      if (c.quit) left_ = true;
      if (c.quit || (!o_.menu && (c.back || c.select || c.click))) left_ = true;
      if (c.quit || c.back || c.select || c.click) return;
      nap();
    }
  }
  void locked_screen(const MenuEntry& e, render::Card card) {
    locked_screen(e.title, e.preview ? e.preview->world() : blank_, std::move(card));
  }

  // Between two frames of a still screen: a window that paces its frames (--max-fps, vsync)
  // already waits in present(); an unpaced one naps, so a fast machine does not spin.
  void nap() const {
    if (!display_.paces()) std::this_thread::sleep_for(o_.screen_frame);
  }

  // Attempts at `file` so far: the records' (with a trainee) or this game's.
  int attempts_at(const std::filesystem::path& file) {
    return o_.attempts_at ? o_.attempts_at(file) : used_[file.string()];
  }
  // Whether settings.max_attempts leaves no attempt at `file` beyond `extra` more.
  bool attempts_used_up(const std::filesystem::path& file, int extra = 0) {
    return o_.settings.max_attempts > 0 && attempts_at(file) + extra >= o_.settings.max_attempts;
  }

  // Plays tasks[index] once; returns true when the trainee asked to play it again.
  bool play(int index) {
    const auto& file = o_.tasks[static_cast<std::size_t>(index)];
    playing_ = file;
    say("play " + file.string());
    std::unique_ptr<task::Session> session;
    try {
      session = std::make_unique<task::Session>(session_options(file));
      display_.begin_scene();
      if (attempts_used_up(session->task_path())) {
        say("no attempts left " + file.string());
        render::Card card;
        card.kicker = session->title();
        card.headline = tr(Word::no_attempts_left, o_.language);
        const int n = o_.settings.max_attempts;
        card.paragraphs = {n == 1 ? tr(Word::no_attempts_one, o_.language)
                                  : tr(Word::no_attempts_many, o_.language, {std::to_string(n)})};
        locked_screen(session->title(), session->world(), std::move(card));
        return false;
      }
      // The start card before the input is made: a mouse dragged on the card does not move
      // the cup (the input starts from a still hand).
      if (reloading_) say("go");  // a reload goes straight on, as the author left it
      else if (!start_screen(*session)) return false;
      reloading_ = false;
      auto input = make_input(o_.input, *session, &display_);
      tracker_ = dynamic_cast<task::TrackerInput*>(input.get());
      session->set_input(std::move(input));
      if (o_.on_start) o_.on_start(*session);
      return run_to_end(*session);
    } catch (const script::ScriptError& e) {
      say(std::string("error ") + e.what());  // file:line: message, for the author too
      reloading_ = false;
      error_screen(e.what());
    } catch (const InputError& e) {
      say(std::string("error ") + e.what());
      reloading_ = false;
      error_screen(e.what());
    }
    return reloading_;  // a save while the error showed: load it again
  }

  // The start card over the session's scene as set up, until space, Enter or a click (true)
  // or esc / closing the window (false: back to the menu, or the end without one).
  bool start_screen(const task::Session& s) {
    say("card");
    view::Overlay hud = overlay_for(s);
    hud.screen = "start";
    hud.input_kind = input_kind(o_.input);
    hud.card = start_card(s, hud.input_kind);
    hud.keys = tr(o_.menu ? Word::keys_start_menu : Word::keys_start_quit, o_.language);
    while (true) {
      const auto c = display_.present(s.world(), hud);
      if (c.quit || (c.back && !o_.menu)) left_ = true;
      if (c.quit || c.back) return false;
      if (c.pause_toggled || c.select || c.click) {
        say("go");
        return true;
      }
      nap();
    }
  }

  // The session until it ends -- its time, the task, or esc (scored and marked abandoned) --
  // then its result screen. Returns true for "again".
  bool run_to_end(task::Session& s) {
    PlayOutcome out;
    WallClockFrames pace;
    bool paused = false;
    std::chrono::steady_clock::time_point paused_at;
    // A pause ends (space again, or the session ends in it): its length goes to on_pause.
    const auto end_pause = [&] {
      if (!paused) return;
      paused = false;
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - paused_at).count();
      if (o_.on_pause) o_.on_pause(s, seconds);
    };
    std::string kind = input_kind(o_.input);
    const bool can_pause = o_.settings.allow_pause;
    const bool can_restart = !attempts_used_up(s.task_path(), 1);  // this attempt is one
    // The instructor's settings take keys away: then the line is built from what is left.
    const auto keys_line = [&] {
      return can_pause && can_restart
                 ? tr(tracker_ ? Word::keys_play_tracker : Word::keys_play, o_.language)
                 : std::string(can_pause ? "space: pause   " : "") + (can_restart ? "r: start again   " : "") +
                       (tracker_ ? "c: calibrate the tracker   " : "") +
                       "esc: stop and see the result   ?: controls   F3: details";
    };
    std::string keys = keys_line();
    while (!s.finished()) {
      // The cap's wait comes before the steps, not between them and the swap: the frame then
      // shows the pose sampled just before it is drawn (a frame's time less latency).
      display_.wait_for_frame();
      const long steps_before = s.steps();
      auto hud = pace.frame(s, display_, paused);
      const auto stepped = std::chrono::steady_clock::now();  // the frame's pose was taken by now
      hud.input_kind = kind;
      hud.keys = keys;
      // A tracker that is lost (unplugged, its stream stopped) need not end the attempt.
      const bool lost = tracker_ != nullptr && !hud.input_message.empty();
      if (lost) hud.keys = tr(Word::keys_lost_tracker, o_.language) + "   " + keys;
      if (o_.settings.hide_volumes) {  // only the marks, as on real glassware
        hud.lines = hide_volumes(hud.lines, hud.marks);
        hud.messages = hide_volumes(hud.messages, hud.marks);
      }
      hud.language = o_.language;
      const auto c = display_.present(s.world(), hud);
      // Only a frame that stepped shows a pose taken this frame (none while the tracker is lost).
      if (o_.on_pose_age && hud.times.pose_age >= 0 && s.steps() > steps_before) {
        o_.on_pose_age(s, hud.times.pose_age +
                              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - stepped).count());
      }
      if (o_.on_frame) o_.on_frame(s);
      if (!paused) ++out.frames;  // the frames of play: a paused one shows the same moment
      if (c.quit) left_ = true;
      if (c.quit || c.back || c.restart) end_pause();
      if (c.quit || c.back) {
        out.quit = true;
        s.end("quit");
        break;
      }
      if (c.restart && can_restart) {  // its own attempt, abandoned: scored and recorded, no result screen
        say("restart");
        out.quit = true;
        s.end("quit");
        end_attempt(s, out);
        return true;
      }
      if (save_seen()) return true;
      if (c.pause_toggled && can_pause) {
        if (paused) {
          end_pause();
        } else {
          paused = true;
          paused_at = std::chrono::steady_clock::now();
          say("pause");
        }
      }
      if (c.calibrate) calibrate_screen(s);
      if (c.use_mouse && lost) {
        take_over_with_mouse(s);
        kind = "mouse";
        keys = keys_line();
      }
      if (left_) {
        end_pause();
        out.quit = true;
        s.end("quit");
        break;
      }
    }
    end_pause();  // the time ran out while paused: cannot happen today, kept for safety
    end_attempt(s, out);
    const std::optional<AttemptHistory> history = o_.history ? o_.history() : std::nullopt;
    char banner[64];
    std::snprintf(banner, sizeof banner, "%.0f / 100 %s", out.score.score, out.score.passed ? "passed" : "not passed");
    say(std::string("result ") + banner + (out.quit ? " (stopped)" : ""));
    if (left_) return false;  // the window closed: nobody is there to read the result
    return result_screen(s, out, banner, history ? &*history : nullptr);
  }

  // The mouse goes on from where the lost tracker left the vessel (the input starts from the
  // session's current pose, as at the start of an attempt); the replay goes on recording
  // the poses the world is given, so the attempt still replays bit for bit.
  void take_over_with_mouse(task::Session& s) {
    say("mouse: takes over from the lost tracker");
    tracker_ = nullptr;
    s.set_input(display_.make_input("mouse"));
  }

  // A session that ended (its time, the task, esc, or a restart): scored and handed to on_end.
  void end_attempt(task::Session& s, PlayOutcome& out) {
    ++used_[s.task_path().string()];
    out.score = s.score();
    last_ = out;
    if (o_.on_end) o_.on_end(s, out);
  }

  bool result_screen(const task::Session& s, const PlayOutcome& out, const std::string& banner,
                     const AttemptHistory* history) {
    view::Overlay hud = overlay_for(s);
    hud.screen = "result";
    hud.score = banner;
    hud.input_kind = input_kind(o_.input);
    hud.card = result_card(s, out, history);
    if (o_.settings.hide_volumes) hide_card_volumes(*hud.card, hud.marks, o_.language);
    // The developer's figures (frames, steps, ms per step, the ledger) only on F3.
    std::istringstream report(task::session_report(s, out.score, out.frames));
    for (std::string line; std::getline(report, line);)
      if (line.rfind("liquid:", 0) == 0 || line.find(" frames, ") != std::string::npos) hud.debug.push_back(line);
    hud.keys = tr(o_.menu ? Word::keys_result_menu : Word::keys_result_quit, o_.language);
    while (true) {
      const auto c = display_.present(s.world(), hud);
      if (c.quit) left_ = true;
      if (c.restart || save_seen()) return true;
      if (c.quit || c.select || c.back) {
        if (!o_.menu) left_ = true;
        return false;
      }
      nap();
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
      hud.title = tr(Word::calibrating, o_.language);
      hud.instruction = step.prompt();
      hud.show_time = false;
      hud.lines = {step.readout()};
      hud.screen = "calibrate";
      hud.keys = tr(Word::keys_calibrate, o_.language);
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
      nap();
    }
  }

  // A script's (or an input's) error on screen until Enter or esc.
  void error_screen(const std::string& message) {
    display_.begin_scene();
    view::Overlay hud;
    hud.language = o_.language;
    hud.title = tr(Word::script_error_title, o_.language);
    hud.instruction = tr(Word::script_error_note, o_.language);
    hud.show_time = false;
    hud.lines = view::wrap_text(message, 80);
    hud.screen = "error";
    hud.keys = tr(o_.menu ? Word::keys_error_menu : Word::keys_error_quit, o_.language);
    while (true) {
      const auto c = display_.present(blank_, hud);
      if (c.quit) left_ = true;
      if (c.quit || c.select || c.back) {
        if (!o_.menu) left_ = true;
        display_.begin_scene();
        return;
      }
      if (save_seen()) {  // the author fixed it: play() loads it again
        display_.begin_scene();
        return;
      }
      nap();
    }
  }

  // --watch: a save asks for the task again, without its start card.
  bool save_seen() {
    if (!o_.saved || !o_.saved(playing_)) return false;
    say("reload");
    reloading_ = true;
    return true;
  }

  const GameOptions& o_;
  view::Display& display_;
  bool reloading_ = false;
  std::filesystem::path playing_;  // the exercise play() last loaded (what --watch reloads)
  std::vector<MenuEntry> entries_;
  int chosen_ = 0;
  bool left_ = false;
  std::optional<PlayOutcome> last_;
  std::map<std::string, int> used_;  // attempts per task file in this game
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
