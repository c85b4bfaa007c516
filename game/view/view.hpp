#pragma once
// The public face of game/view: from the liquid world and the task's HUD information to a
// picture, in a window or offscreen, plus the `mouse` and `gamepad` pose inputs of the window.
//
// How the task runtime uses it (pourlab play / replay):
//
//   view::DisplayOptions opts;             // filled by add_display_options on the subcommand
//   auto display = view::Display::open(opts);          // throws InputError on bad options
//   auto input = display->make_input("mouse");         // when the user chose --input mouse
//   loop:
//     step the world k fixed steps (k from the wall clock in a window, 1 offscreen)
//     if (display->wants_frame()) {                    // cheap: false when headless
//       view::Overlay hud = ...;                       // title, time, marks, frame times
//       auto c = display->present(world, hud);         // draws, writes frames, polls events
//       if (c.quit || c.back) break; if (c.restart) ...; if (c.pause_toggled) ...;
//     }
//   display->close(world, final_hud);                  // writes --snapshot, ends --video
//
// Drawing never slows the fixed step: the runtime steps the world by simulation time and
// calls present() at most once per batch of steps; a slow frame means more steps before the
// next present (frames are dropped, never steps). present() only reads the world.
#include <CLI/CLI.hpp>

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "render/render.hpp"
#include "task/input.hpp"

namespace pourlab::liquid {
class World;
}

namespace pourlab::view {

enum class DisplayMode {
  automatic,  // a window when $DISPLAY (or $WAYLAND_DISPLAY) is set, otherwise offscreen
  window,     // an SDL2 window; fails with a clear message when there is no display
  offscreen,  // OSMesa (or EGL surfaceless); draws only what --snapshot/--frames-dir/--video need
};

/// What the display options of `pourlab play` and `pourlab replay` ask for.
struct DisplayOptions {
  DisplayMode mode = DisplayMode::automatic;
  std::string snapshot;    // --snapshot FILE.png: the last frame; empty = none
  std::string frames_dir;  // --frames-dir DIR: frame_000000.png, ... (created if missing)
  int every = 1;           // --every K: keep every K-th presented frame (>= 1)
  int width = 1280;        // --size WxH (16..8192 each)
  int height = 720;
  std::string video;       // --video FILE.mp4: raw frames piped to ffmpeg; empty = none
  bool antialias = false;  // --antialias: 4x multisampling of every edge (docs/rendering.md)
  /// --liquid-look fluid|beads: the falling liquid as one smoothed, glossy surface (the
  /// default) or as shaded spheres (docs/rendering.md, "The liquid's look"). Drawing only.
  render::LiquidLook liquid_look = render::LiquidLook::fluid;
  /// --max-fps N: a window's frames per second at most (0 = uncapped, no vsync). The window
  /// asks for vsync and, unless it is given at a refresh rate of N or less, sleeps to keep
  /// to N (core/frame_pacer.hpp). Never changes a result: steps follow the recorded time.
  int max_fps = 60;
  /// Stereo and the viewer's screen (--stereo, --eye-separation, the calibration's screen and
  /// distance: game/app/support_stereo.hpp); off = the one picture, as before.
  render::StereoView stereo;

  /// True when something asks for pictures offscreen (a snapshot, frames or a video).
  bool wants_pictures() const { return !snapshot.empty() || !frames_dir.empty() || !video.empty(); }
};

/// Adds --display, --snapshot, --frames-dir, --every, --size, --video, --antialias, --liquid-look and --max-fps to `command`, all
/// validated by CLI11 (a bad value is a one-line message and exit code 2).
void add_display_options(CLI::App& command, DisplayOptions& options);

/// Parses "WxH" (e.g. "1280x720"); throws InputError naming the value otherwise.
void parse_size(std::string_view text, int& width, int& height);

/// Text as HUD lines of at most `width` characters: greedy word wrap at spaces, a newline
/// ends a line, and a word wider than the panel (a long path) is cut at the width.
std::vector<std::string> wrap_text(const std::string& text, std::size_t width);

/// A mark on a vessel's wall: a line at the level that holds `volume` cc when the vessel is
/// upright (the view converts volume to height with the vessel's shape), with a label.
struct Mark {
  int vessel = 0;  // index of the vessel in the world
  double volume = 0;
  std::string label;  // e.g. "150 ml"; empty = no label
};

/// Graduations printed on a vessel's wall every `step` cc up to its upright capacity, at the
/// heights that hold those volumes upright (the view converts with the vessel's shape).
struct Graduation {
  int vessel = 0;  // index of the vessel in the world
  double step = 0;
};

/// Where the frame's wall-clock time went, in milliseconds (the paper's split). The runtime
/// measures input, simulation and script; the display fills `drawing` of the previous frame
/// through Display::last_drawing_ms().
struct FrameTimes {
  double input = 0;
  double simulation = 0;
  double script = 0;
  double drawing = 0;
  /// A tracker input's pose age when the step took it (its record's time on the wire plus
  /// the time since it arrived), ms; < 0: the input is not a tracker.
  double pose_age = -1;
};

/// A spot on the floor or counter (scene:add_place) drawn as a ring with its label: where the
/// task wants a vessel carried or set down. The camera frames it with the vessels.
struct Place {
  std::string label;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // the ring's centre (world, cm)
  double radius = 6;
};

/// What the task runtime tells the trainee this frame.
struct Overlay {
  std::string title;        // task title
  std::string instruction;  // the brief / current instruction
  double time = 0;          // simulation time (s)
  double time_limit = 0;    // 0 = no limit
  bool show_time = true;    // false on screens where no time runs (the menu, an error)
  std::vector<std::string> messages;  // messages from the task to the trainee (newest last)
  std::vector<std::string> lines;     // extra HUD lines (volumes, hints)
  std::vector<Mark> marks;
  std::vector<Graduation> graduations;
  std::vector<Place> places;
  std::string score;        // shown large when non-empty (the end of the task)
  int held = -1;            // index of the held vessel in the world; -1 = none
  FrameTimes times;
  bool paused = false;
  std::string input_message;  // e.g. "tracker lost" while the input is invalid
  /// The tap the task's schedules run next (index among the world's taps; -1 = none) and
  /// in how many seconds: cued on screen during play (a pulsing ring and "next in 1.2 s").
  int next_tap = -1;
  double next_tap_in = 0;

  // The screens around the exercise (docs/rendering.md, "Screens").
  std::string screen = "play";  // "menu", "start", "play", "result", "error", "calibrate"
  std::optional<render::Card> card;  // the start card or the result, over the dimmed scene
  std::string menu_heading;              // the menu: its heading and one card per exercise
  std::vector<render::MenuItem> menu;
  std::string keys;                  // every key of this screen, along the bottom edge
  /// Who moves the held vessel: "mouse", "gamepad", "tracker", "demo", "replay" (or empty):
  /// the `?` overlay lists its controls, and "demo" is tagged DEMO for the whole session.
  std::string input_kind;
  /// The exercise's scene set (the task's `set`: "lab", "kitchen"; empty = the bare floor).
  std::string set;
  /// The task's `bubble_level`: the held vessel's bubble level is drawn (default: not).
  bool bubble_level = false;
  /// The task's controls beyond the pose (Session::controls): the `?` overlay lists their keys.
  std::vector<task::ControlDecl> task_controls;
  /// Developer figures (frames, steps, ms per step, the ledger): only on the F3 overlay.
  std::vector<std::string> debug;
  /// The newest lines the task printed (Session::console()), for the F2 console overlay.
  std::vector<std::string> console;
  /// The language of the HUD's own words (time, PAUSED, the `?` overlay): view/ui_words.hpp.
  std::string language = "en";
  /// The trainee's head against its rest (cm in the screen's frame: task::PoseInput::
  /// head_offset) from a tracker station on it: the eyes' midpoint is then this plus the
  /// viewing distance in front of the screen's centre (render.hpp, StereoView::head); none =
  /// at rest. Drawing only: never recorded.
  std::optional<Eigen::Vector3d> head_offset;
};

/// The lines of the `?` overlay for an input kind (as Overlay::input_kind): its controls,
/// then the task's own controls' bindings (mouse and gamepad: window_input.hpp), then the keys
/// every screen shares, in `language` (view/ui_words.hpp). Unknown kinds get the shared keys only.
std::vector<std::string> controls_help(const std::string& input_kind, const std::string& language = "en",
                                       const std::vector<task::ControlDecl>& task_controls = {});
/// An input kind ("mouse") as the trainee reads it in `language` ("マウス").
std::string input_name(const std::string& input_kind, const std::string& language);

/// What the user did in the window since the last present().
struct Controls {
  bool quit = false;           // the window closed: leave the game
  bool back = false;           // esc (gamepad B): leave this screen (the menu: the game)
  bool restart = false;        // r (gamepad back): play the exercise again from the start
  bool pause_toggled = false;  // space (gamepad start)
  bool up = false, down = false;  // arrow keys up and down (d-pad): the menu's choice
  bool select = false;         // Enter (gamepad A): choose, go on
  bool calibrate = false;      // c: the in-game tracker calibration
  bool use_mouse = false;      // tab: the mouse takes over from a tracker that is lost
  bool click = false;          // a left click (press and release without a drag): go on
  bool help_toggled = false;   // ?: the controls overlay (the Display keeps it shown)
  bool debug_toggled = false;  // F3: the developer figures (the Display keeps them shown)
  bool console_toggled = false;  // F2 or `: the task's print() lines (the Display keeps them shown)
  std::string text;            // text typed since the last present() (UTF-8), for the sign-in
  int erase = 0;               // backspaces pressed since then
};

class Display {
 public:
  virtual ~Display() = default;

  /// Opens the display the options ask for. Headless (offscreen with no snapshot, frames or
  /// video): nothing is drawn and no GL context is made. Throws InputError with a clear
  /// message (no display for --display window, no ffmpeg for --video, an unwritable path).
  static std::unique_ptr<Display> open(const DisplayOptions& options);

  /// "window", "offscreen (OSMesa)", "offscreen (EGL surfaceless)", "headless".
  virtual std::string describe() const = 0;

  /// How a window's frames are paced: "vsync at 60 Hz", "capped at 60 frames/s" (no vsync,
  /// or a display faster than --max-fps), "uncapped" (--max-fps 0, or not a window).
  virtual std::string pacing() const { return "uncapped"; }
  /// Whether present() waits for the frame's time itself (vsync or the cap): callers then
  /// need no nap of their own between frames.
  virtual bool paces() const { return false; }
  /// Waits now for the next frame's time (the cap), so that a caller can step after it and
  /// draw the freshest pose; the next present() then does not wait again. Without a cap
  /// (or vsync, which waits in the swap) it returns at once.
  virtual void wait_for_frame() {}

  /// Whether the next present() will draw (window, frames, video); false when headless or
  /// when only a snapshot is asked for (close() draws that). Lets the runtime skip the HUD.
  virtual bool wants_frame() const = 0;

  /// Draws the world and HUD (when wants_frame()), writes a PNG every K-th frame and a video
  /// frame, and in a window polls events. Never steps or changes the world.
  virtual Controls present(const liquid::World& world, const Overlay& overlay) = 0;

  /// The next present() shows another world (a new session, the menu's backdrop): frame
  /// the camera and the floor on it again instead of keeping the first world's.
  virtual void begin_scene() = 0;

  /// The input a window plays with when --input names none: "gamepad" when a controller is
  /// plugged in, else "mouse"; "demo" without a window (headless runs keep the demo).
  virtual std::string preferred_input() const { return describe() == "window" ? "mouse" : "demo"; }

  /// A picture of `world` for a menu card: the scene a session of it would show (its camera,
  /// floor, set and the overlay's marks and graduations, without labels or any HUD), drawn
  /// at twice width x height and halved (antialiased edges). Null when nothing can be drawn
  /// (headless). Leaves the next present() as it would have been.
  virtual std::shared_ptr<const render::Image> picture(const liquid::World& /*world*/, const Overlay& /*overlay*/,
                                                       int /*width*/, int /*height*/) {
    return nullptr;
  }

  /// The gamepad's rumble (the thin seam of touch, game/app/touch_plan.hpp): both motors'
  /// strengths 0..1 for `ms` milliseconds, to every plugged-in controller that rumbles
  /// (SDL_GameControllerRumble). True when one took it; false without a window or a pad.
  virtual bool rumble(double /*low*/, double /*high*/, int /*ms*/) { return false; }

  /// The wall-clock time of the last draw (ms), for the HUD's frame-time split.
  virtual double last_drawing_ms() const = 0;

  /// The `mouse` and `gamepad` inputs, fed by the window's events ("mouse": move in the
  /// horizontal plane, wheel for height, right-drag or arrow keys to tilt; "gamepad": left
  /// stick moves, right stick tilts, triggers for height). Throws InputError when the name is
  /// unknown or the display has no window to take events from. Each call starts from a
  /// still hand: what the keys did before (in a menu) does not carry into the new input.
  virtual std::unique_ptr<task::PoseInput> make_input(std::string_view name) = 0;

  /// Draws the final frame for --snapshot (if asked for), writes it, and ends the video.
  /// Safe to call once; the destructor closes without a snapshot if close was never called.
  virtual void close(const liquid::World& world, const Overlay& overlay) = 0;
};

}  // namespace pourlab::view
