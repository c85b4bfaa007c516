// The Display (view.hpp): chooses the context, draws frames, writes pictures, polls the
// window. One class: a headless display is simply one without a renderer.
#include <SDL2/SDL.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "core/errors.hpp"
#include "core/frame_pacer.hpp"
#include "core/text_quote.hpp"
#include "view/scene_builder.hpp"
#include "view/video_writer.hpp"
#include "view/window_input.hpp"

namespace pourlab::view {

namespace {

bool has_display_env() {
  const char* x = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (x != nullptr && *x != '\0') || (w != nullptr && *w != '\0');
}

void check_writable_parent(const std::string& option, const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent)) {
    throw InputError(option + " " + quote(path, 200) + ": folder " + quote(parent.string(), 200) + " does not exist");
  }
}

constexpr int kVideoFps = 60;

class GlDisplay final : public Display {
 public:
  explicit GlDisplay(const DisplayOptions& o) : opts_(o) {
    if (!o.snapshot.empty()) check_writable_parent("--snapshot", o.snapshot);
    if (!o.video.empty()) check_writable_parent("--video", o.video);
    if (!o.frames_dir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(o.frames_dir, ec);
      if (ec || !std::filesystem::is_directory(o.frames_dir)) {
        throw InputError("--frames-dir " + quote(o.frames_dir, 200) + ": cannot create the folder (" + ec.message() + ")");
      }
    }
    const bool window = o.mode == DisplayMode::window ||
                        (o.mode == DisplayMode::automatic && has_display_env());
    try {
      if (window) {
        if (!has_display_env()) {
          throw InputError("--display window: no display ($DISPLAY is not set); use "
                           "--display offscreen, or run under xvfb-run");
        }
        try {
          context_ = render::make_window_context("pourlab", o.width, o.height);
          window_ = true;
        } catch (const render::RenderError& e) {
          if (o.mode == DisplayMode::window) throw InputError(std::string("--display window: ") + e.what());
          // auto: a display that does not answer; fall back to offscreen and say so.
          std::fprintf(stderr, "pourlab: no window (%s); drawing offscreen\n", e.what());
        }
      }
      if (!window_ && o.wants_pictures()) context_ = render::make_offscreen_context();
      if (context_) renderer_ = std::make_unique<render::Renderer>(*context_);
      if (renderer_ && o.antialias) renderer_->set_samples(4);
      if (renderer_) renderer_->set_liquid_look(o.liquid_look);
    } catch (const render::RenderError& e) {
      throw InputError(std::string("display: ") + e.what());
    }
    if (!o.video.empty()) video_ = std::make_unique<VideoWriter>(o.video, o.width, o.height, kVideoFps);
    hand_ = std::make_shared<HandState>();
    if (window_) choose_pacing();
    if (window_) {
      // Controllers already plugged in announce themselves as SDL_CONTROLLERDEVICEADDED.
      SDL_GameControllerEventState(SDL_ENABLE);
    }
  }

  ~GlDisplay() override {
    pads_.reset();
    renderer_.reset();
    context_.reset();
  }

  bool rumble(double low, double high, int ms) override { return window_ && pads_->rumble(low, high, ms); }

  std::string describe() const override {
    if (!context_) return "headless";
    return window_ ? "window" : "offscreen (" + context_->name() + ")";
  }

  std::string pacing() const override {
    char text[64];
    if (vsync_) std::snprintf(text, sizeof text, "vsync at %d Hz", refresh_hz_);
    else if (pacer_.hz() > 0) std::snprintf(text, sizeof text, "capped at %.0f frames/s", pacer_.hz());
    else return "uncapped";
    return text;
  }

  bool paces() const override { return vsync_ || pacer_.hz() > 0; }

  void wait_for_frame() override {
    if (!window_ || waited_) return;
    pacer_.wait();
    waited_ = true;
  }

  bool wants_frame() const override {
    return window_ || !opts_.frames_dir.empty() || video_ != nullptr;
  }

  Controls present(const liquid::World& world, const Overlay& overlay) override {
    Controls c;
    // The frame cap: every screen's loop (menu, cards, play) goes through here, so one
    // wait serves them all (vsync instead waits in the swap).
    if (window_ && !waited_) pacer_.wait();
    waited_ = false;
    if (window_) poll(c);
    if (c.help_toggled) toggles_.help = !toggles_.help;
    if (c.debug_toggled) toggles_.debug = !toggles_.debug;
    if (c.console_toggled) toggles_.console = !toggles_.console;
    if (!renderer_ || !wants_frame()) return c;
    draw(world, overlay);
    if (window_) renderer_->present_to_window();
    const bool keep_frame = !opts_.frames_dir.empty() && frame_ % opts_.every == 0;
    if (keep_frame || video_) {
      const render::Image img = renderer_->read();
      if (keep_frame) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%06ld.png", written_++);
        write(opts_.frames_dir + "/" + name, img);
      }
      if (video_) video_->write(img);
    }
    ++frame_;
    return c;
  }

  void begin_scene() override { camera_.reset(); }

  double last_drawing_ms() const override { return drawing_ms_; }

  std::shared_ptr<const render::Image> picture(const liquid::World& world, const Overlay& overlay, int width,
                                               int height) override {
    if (!renderer_ || width < 1 || height < 1) return nullptr;
    // The renderer's framebuffer follows the size of each draw, so the next present() draws
    // at its own size again; the picture's draw counts in no frame's time.
    renderer_->draw(picture_scene(world, overlay), 2 * width, 2 * height);
    return std::make_shared<const render::Image>(render::half_size(renderer_->read()));
  }

  std::string preferred_input() const override {
    if (!window_) return "demo";
    for (int i = 0; i < SDL_NumJoysticks(); ++i)
      if (SDL_IsGameController(i)) return "gamepad";
    return "mouse";
  }

  std::unique_ptr<task::PoseInput> make_input(std::string_view name) override {
    if (name != "mouse" && name != "gamepad" && name != "gyro") {
      throw InputError("--input " + quote(name) + ": the display offers only mouse, gamepad and gyro");
    }
    if (!window_) {
      throw InputError("--input " + quote(name) + ": needs a window (a display, or "
                       "--display window); offscreen there is no mouse or gamepad");
    }
    {
      std::lock_guard lock(hand_->mutex);
      hand_->offset.setZero();
      hand_->theta = hand_->phi = 0;
      hand_->analog = {};  // a restarted exercise starts with its valves closed
      hand_->level_requested = false;
    }
    if (name == "mouse") return make_mouse_input(hand_);
    if (name == "gyro") return make_gyro_input(hand_, HandGains{});
    return make_gamepad_input(hand_, HandGains{});
  }

  void close(const liquid::World& world, const Overlay& overlay) override {
    if (closed_) return;
    closed_ = true;
    if (renderer_ && !opts_.snapshot.empty()) {
      draw(world, overlay);
      write(opts_.snapshot, renderer_->read());
    }
    if (video_) {
      video_->finish();
      video_.reset();
    }
  }

 private:
  // vsync when the driver gives it and the display refreshes no faster than --max-fps (the
  // swap then waits for the display); otherwise the sleep-based cap at --max-fps. A display
  // whose rate SDL does not know gets the cap, not vsync: its swap may not wait at all.
  void choose_pacing() {
    if (opts_.max_fps <= 0) {
      context_->set_vsync(false);
      return;
    }
    refresh_hz_ = context_->refresh_hz();
    if (refresh_hz_ > 0 && refresh_hz_ <= opts_.max_fps && context_->set_vsync(true)) {
      vsync_ = true;
      return;
    }
    context_->set_vsync(false);
    pacer_.set_hz(opts_.max_fps);
  }

  void poll(Controls& c) {
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      pads_->on_event(e);
      handle_event(e, *hand_, gains_, c);
    }
    pads_->read(*hand_);
  }

  void draw(const liquid::World& world, const Overlay& overlay) {
    const auto t0 = std::chrono::steady_clock::now();
    if (!camera_) {
      camera_ = frame_camera(world, overlay.places);
      floor_ = frame_floor(world, overlay.places);
      set_ = fit_set(world, overlay.set, floor_, overlay.places);
    }
    int w = opts_.width, h = opts_.height;
    // In a window without frames or video to keep at --size, draw at the window's size.
    if (window_ && opts_.frames_dir.empty() && !video_) context_->drawable_size(w, h);
    w = std::max(w, 16);
    h = std::max(h, 16);
    render::Scene scene = build_scene(world, overlay, *camera_, floor_, drawing_ms_, toggles_);
    scene.set = set_;
    scene.stereo = opts_.stereo;
    if (overlay.head_offset)
      scene.stereo.head = Eigen::Vector3d(0, 0, opts_.stereo.viewing_distance_cm) + *overlay.head_offset;
    if (window_ && toggles_.debug) scene.hud_right.push_back("frames: " + pacing());  // F3
    renderer_->draw(scene, w, h);
    drawing_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }

  static void write(const std::string& path, const render::Image& img) {
    try {
      render::write_png(path, img);
    } catch (const render::RenderError& e) {
      throw InputError(e.what());
    }
  }

  DisplayOptions opts_;
  std::unique_ptr<render::Context> context_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<VideoWriter> video_;
  std::unique_ptr<Gamepads> pads_ = std::make_unique<Gamepads>();
  std::shared_ptr<HandState> hand_;
  HandGains gains_;
  bool window_ = false;
  bool vsync_ = false;
  int refresh_hz_ = 0;
  FramePacer pacer_;  // the cap when vsync does not pace (hz 0: uncapped)
  bool waited_ = false;  // wait_for_frame() has waited for the coming present()
  bool closed_ = false;
  long frame_ = 0, written_ = 0;
  double drawing_ms_ = 0;
  ViewToggles toggles_;  // ? and F3: kept across screens until pressed again
  std::optional<render::Camera> camera_;
  render::Floor floor_;
  render::SetDraw set_;  // fitted with the camera, once per scene
};

}  // namespace

std::unique_ptr<Display> Display::open(const DisplayOptions& options) {
  return std::make_unique<GlDisplay>(options);
}

}  // namespace pourlab::view
