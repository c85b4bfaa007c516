// The window path (run under xvfb-run by ctest): an SDL2 window opens, draws the same
// pixels as the offscreen context, takes scripted input (SDL_PushEvent) for the mouse
// input and the controls, and closes.
#include <gtest/gtest.h>

#include <SDL2/SDL.h>

#include <chrono>
#include <cstdio>

#include "image_compare.hpp"
#include "liquid/liquid.hpp"
#include "render/render.hpp"
#include "test_scenes.hpp"
#include "view/view.hpp"

namespace pourlab {
namespace {

// The same pixels in a window as offscreen, for the bare floor and for each scene set.
void expect_window_matches_offscreen(const render::Scene& scene) {
  render::Image offscreen;
  {
    auto ctx = render::make_offscreen_context();
    render::Renderer r(*ctx);
    r.draw(scene, 320, 240);
    offscreen = r.read();
  }
  auto win = render::make_window_context("pourlab test", 320, 240);
  render::Renderer r(*win);
  r.draw(scene, 320, 240);
  r.present_to_window();
  const auto windowed = r.read();
  const auto d = render::testing::compare(windowed, offscreen, 16);
  EXPECT_LT(d.mean_abs, 1.0);
  EXPECT_LT(d.fraction_over, 0.005);
}

TEST(WindowPath, SameFrameAsOffscreen) {
  render::testing::Shapes shapes;
  expect_window_matches_offscreen(render::testing::catch_scene(shapes, 1500));
}

TEST(WindowPath, SameFrameAsOffscreenInEachSet) {
  render::testing::Shapes shapes;
  for (auto kind : {render::SetKind::lab, render::SetKind::kitchen})
    expect_window_matches_offscreen(render::testing::set_scene(shapes, kind, 1500));
}

void push_key(SDL_Keycode key) {
  SDL_Event e{};
  e.type = SDL_KEYDOWN;
  e.key.keysym.sym = key;
  ASSERT_EQ(SDL_PushEvent(&e), 1) << SDL_GetError();
}

TEST(WindowPath, DisplayTakesScriptedInputAndCloses) {
  liquid::World world;
  liquid::VesselDef cup = liquid::default_vessel_def();
  cup.shape = geometry::parse_shape("cylinder:r=4,h=12");
  cup.pose.position = {0, 8, 0};
  cup.contents_cc = {150};
  world.add_vessel(cup);

  view::DisplayOptions o;
  o.mode = view::DisplayMode::window;
  o.width = 320;
  o.height = 240;
  o.max_fps = 0;  // the tests' windows are uncapped (--max-fps 0): they must not wait for frames
  auto display = view::Display::open(o);
  EXPECT_EQ(display->describe(), "window");
  EXPECT_EQ(display->pacing(), "uncapped");
  EXPECT_FALSE(display->paces());
  EXPECT_TRUE(display->wants_frame());
  auto mouse = display->make_input("mouse");
  auto pad = display->make_input("gamepad");
  geometry::Pose start;
  start.position = {0, 8, 0};
  EXPECT_NEAR((mouse->sample(0, start).pose.position - start.position).norm(), 0, 1e-12);

  // Left-drag 40 px right, one wheel notch up, one arrow key: moves and tilts the cup.
  SDL_Event drag{};
  drag.type = SDL_MOUSEMOTION;
  drag.motion.state = SDL_BUTTON_LMASK;
  drag.motion.xrel = 40;
  ASSERT_EQ(SDL_PushEvent(&drag), 1);
  SDL_Event wheel{};
  wheel.type = SDL_MOUSEWHEEL;
  wheel.wheel.y = 1;
  ASSERT_EQ(SDL_PushEvent(&wheel), 1);
  push_key(SDLK_LEFT);
  push_key(SDLK_SPACE);
  push_key(SDLK_r);
  view::Overlay hud;
  hud.title = "window test";
  auto c = display->present(world, hud);
  EXPECT_TRUE(c.pause_toggled);
  EXPECT_TRUE(c.restart);
  EXPECT_FALSE(c.quit);
  const auto s = mouse->sample(1.0 / 120, start);
  EXPECT_TRUE(s.valid);
  EXPECT_NEAR(s.pose.position.x(), 40 * 0.05, 1e-9);
  EXPECT_NEAR(s.pose.position.y(), 8 + 0.5, 1e-9);
  EXPECT_GT(s.pose.orientation.theta, 0.0);

  // No controller on a virtual X server: the gamepad says so rather than move anything.
  const auto g = pad->sample(0.1, start);
  EXPECT_FALSE(g.valid);
  EXPECT_NE(g.message.find("gamepad"), std::string::npos);

  // The menu's keys: up, down, Enter, c; esc leaves the screen (back), it does not close
  // the window.
  push_key(SDLK_UP);
  push_key(SDLK_RETURN);
  push_key(SDLK_c);
  c = display->present(world, hud);
  EXPECT_TRUE(c.up && c.select && c.calibrate);
  EXPECT_FALSE(c.down || c.back || c.quit);
  push_key(SDLK_ESCAPE);
  c = display->present(world, hud);
  EXPECT_TRUE(c.back);
  EXPECT_FALSE(c.quit);
  display->close(world, hud);
}

// --max-fps: a window keeps to its cap (vsync at a display no faster than it, else the
// sleep-based cap) and 0 lets it run as fast as it draws.
TEST(WindowPath, TheFrameCapPacesPresentAndZeroLetsItRun) {
  liquid::World world;
  view::Overlay hud;
  const auto seconds_for = [&](int max_fps, int frames, std::string& pacing, bool wait_first = false) {
    view::DisplayOptions o;
    o.mode = view::DisplayMode::window;
    o.width = 160;
    o.height = 120;
    o.max_fps = max_fps;
    auto display = view::Display::open(o);
    pacing = display->pacing();
    EXPECT_EQ(display->paces(), max_fps > 0) << pacing;
    // The first frame starts the schedule and the second waits for its first tick, so t0 is
    // on the schedule even when the first draw was slow (a loaded machine: the 10 ticks then
    // counted from a t0 late by more than a period came out short, 0.43 s of 0.45).
    display->present(world, hud);
    display->present(world, hud);
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < frames; ++i) {
      if (wait_first) display->wait_for_frame();  // the game's order: wait, step, present
      display->present(world, hud);
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    display->close(world, hud);
    return s;
  };
  std::string capped, uncapped;
  const double at_20 = seconds_for(20, 10, capped);
  EXPECT_NE(capped.find("20"), std::string::npos) << capped;  // "capped at 20 frames/s" (Xvfb: no vsync at 20 Hz)
  EXPECT_GE(at_20, (10 - 1) / 20.0) << capped;  // 10 ticks after the first frame, which may have drawn into the first
  // wait_for_frame() takes the frame's wait: present() does not wait a second time.
  std::string waited;
  const double waiting_first = seconds_for(20, 10, waited, true);
  EXPECT_GE(waiting_first, (10 - 1) / 20.0);
  EXPECT_LT(waiting_first, 15 / 20.0) << "one wait a frame, not two";
  const double free_run = seconds_for(0, 10, uncapped);
  EXPECT_EQ(uncapped, "uncapped");
  EXPECT_LT(free_run, at_20) << "uncapped is not held back";
  std::string usual;
  seconds_for(60, 0, usual);  // what --max-fps's default gives on this display
  std::printf("10 frames: %s %.3f s, %s %.3f s; the default: %s\n", capped.c_str(), at_20, uncapped.c_str(), free_run,
              usual.c_str());
}

}  // namespace
}  // namespace pourlab
