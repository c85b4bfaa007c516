// game/view without a window: the options, the headless and offscreen Displays (snapshot,
// frames), and the scene built from a real liquid world.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/errors.hpp"
#include "liquid/liquid.hpp"
#include "view/scene_builder.hpp"
#include "view/video_writer.hpp"
#include "view/view.hpp"

namespace pourlab::view {
namespace {

namespace fs = std::filesystem;

// A cup holding 200 cc under a running tap, after half a second.
liquid::World cup_world() {
  liquid::WorldDef def = liquid::default_world_def();
  def.has_floor = true;
  def.floor_height = 0;
  liquid::World w(def);
  liquid::VesselDef cup = liquid::default_vessel_def();
  cup.name = "cup";
  cup.shape = geometry::parse_shape("cylinder:r=4,h=12,wall=0.2");
  cup.pose.position = {0, 8, 0};
  cup.held = true;
  cup.contents_cc = {200};
  w.add_vessel(cup);
  liquid::TapDef tap = liquid::default_tap_def();
  tap.position = {0, 35, 0};
  tap.rate_cc_s = 40;
  w.add_tap(tap);
  for (int i = 0; i < 60; ++i) w.step();
  return w;
}

DisplayOptions parse(std::vector<std::string> args) {
  CLI::App app;
  DisplayOptions o;
  add_display_options(app, o);
  std::reverse(args.begin(), args.end());
  app.parse(args);
  return o;
}

TEST(DisplayOptionsTest, ParsesEveryOption) {
  const auto o = parse({"--display", "offscreen", "--snapshot", "a.png", "--frames-dir", "f",
                        "--every", "3", "--size", "640x480", "--video", "v.mp4"});
  EXPECT_EQ(o.mode, DisplayMode::offscreen);
  EXPECT_EQ(o.snapshot, "a.png");
  EXPECT_EQ(o.frames_dir, "f");
  EXPECT_EQ(o.every, 3);
  EXPECT_EQ(o.width, 640);
  EXPECT_EQ(o.height, 480);
  EXPECT_EQ(o.video, "v.mp4");
  EXPECT_EQ(parse({}).mode, DisplayMode::automatic);
  EXPECT_EQ(parse({"--display", "window"}).mode, DisplayMode::window);
}

TEST(DisplayOptionsTest, RejectsBadValuesWithAClearMessage) {
  EXPECT_THROW(parse({"--display", "screen"}), CLI::ParseError);
  EXPECT_THROW(parse({"--every", "0"}), CLI::ParseError);
  for (const char* bad : {"640", "640x", "x480", "8x8", "640x480x2", "99999x10", "axb"}) {
    try {
      parse({"--size", bad});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const CLI::ParseError& e) {
      EXPECT_NE(std::string(e.what()).find("--size"), std::string::npos) << e.what();
    }
  }
}

TEST(DisplayTest, HeadlessDrawsNothingAndHasNoInputs) {
  DisplayOptions o;
  o.mode = DisplayMode::offscreen;
  auto d = Display::open(o);
  EXPECT_EQ(d->describe(), "headless");
  EXPECT_FALSE(d->wants_frame());
  const auto w = cup_world();
  const auto c = d->present(w, Overlay{});
  EXPECT_FALSE(c.quit || c.restart || c.pause_toggled);
  EXPECT_THROW(d->make_input("mouse"), InputError);
  d->close(w, Overlay{});
}

TEST(DisplayTest, SnapshotIsTheFinalFrameAtTheRequestedSize) {
  DisplayOptions o;
  o.mode = DisplayMode::offscreen;
  o.snapshot = ::testing::TempDir() + "/view_snapshot.png";
  o.width = 320;
  o.height = 240;
  fs::remove(o.snapshot);
  auto d = Display::open(o);
  EXPECT_NE(d->describe().find("offscreen"), std::string::npos);
  EXPECT_FALSE(d->wants_frame()) << "a snapshot alone needs only the last frame";
  const auto w = cup_world();
  Overlay hud;
  hud.title = "Catch";
  hud.held = 0;
  hud.marks.push_back({0, 300, "300 ml"});
  d->close(w, hud);
  const auto img = render::read_png(o.snapshot);
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 240);
  int blue = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto p = img.at(x, y);
      blue += p[2] > 120 && p[2] > p[0] + 60;
    }
  EXPECT_GT(blue, 300) << "the cup's liquid and the stream should be in the picture";
}

TEST(DisplayTest, FramesDirKeepsEveryKthFrame) {
  DisplayOptions o;
  o.mode = DisplayMode::offscreen;
  o.frames_dir = ::testing::TempDir() + "/view_frames";
  fs::remove_all(o.frames_dir);
  o.every = 2;
  o.width = 64;
  o.height = 48;
  auto d = Display::open(o);
  EXPECT_TRUE(d->wants_frame());
  const auto w = cup_world();
  for (int i = 0; i < 5; ++i) d->present(w, Overlay{});
  d->close(w, Overlay{});
  int files = 0;
  for (const auto& e : fs::directory_iterator(o.frames_dir)) files += e.path().extension() == ".png";
  EXPECT_EQ(files, 3);  // frames 0, 2, 4
  EXPECT_TRUE(fs::exists(o.frames_dir + "/frame_000002.png"));
  EXPECT_GT(d->last_drawing_ms(), 0);
}

TEST(DisplayTest, BadPathsAndMissingToolsAreInputErrors) {
  DisplayOptions o;
  o.mode = DisplayMode::offscreen;
  o.snapshot = "/nonexistent-folder/x.png";
  try {
    Display::open(o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder"), std::string::npos);
  }
  DisplayOptions v;
  v.mode = DisplayMode::offscreen;
  v.video = ::testing::TempDir() + "/v.mp4";
  if (find_ffmpeg().empty()) {
    try {
      Display::open(v);
      FAIL();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("ffmpeg"), std::string::npos);
    }
  }
  DisplayOptions win;
  win.mode = DisplayMode::window;
  if (std::getenv("DISPLAY") == nullptr) EXPECT_THROW(Display::open(win), InputError);
}

TEST(SceneBuilderTest, DrawsWhatTheWorldHolds) {
  const auto w = cup_world();
  Overlay hud;
  hud.held = 0;
  hud.marks = {{0, 300, "300 ml"}, {7, 10, "no such vessel"}};
  hud.time = 1.5;
  hud.time_limit = 60;
  const auto cam = frame_camera(w);
  const auto s = build_scene(w, hud, cam, frame_floor(w), 3.0);
  const auto id = w.vessel_id(0);
  const auto st = w.vessel(id);
  ASSERT_EQ(s.vessels.size(), 1u);
  EXPECT_DOUBLE_EQ(s.vessels[0].volume, st.volume_cc);
  EXPECT_DOUBLE_EQ(s.vessels[0].level, st.level);
  EXPECT_TRUE(s.vessels[0].held);
  EXPECT_TRUE(s.level.shown);
  EXPECT_EQ(s.particles.size(), w.particles().size());
  EXPECT_GT(s.particles.size(), 0u) << "the tap has been running for half a second";
  ASSERT_EQ(s.marks.size(), 1u) << "a mark on a missing vessel is dropped";
  EXPECT_NEAR(s.marks[0].height, w.shape(id).level({}, 300), 1e-12);
  EXPECT_NEAR(s.particle_radius, render::droplet_radius(10), 1e-12);
  EXPECT_EQ(s.taps.size(), 1u);
  EXPECT_DOUBLE_EQ(s.floor.y, 0.0);
  // The camera looks at the scene from in front and above.
  EXPECT_GT(cam.eye.y(), cam.target.y());
  EXPECT_GT(cam.eye.z(), cam.target.z());
  bool time_line = false;
  for (const auto& l : s.hud_left) time_line = time_line || l == "time 1.5 / 60 s";
  EXPECT_TRUE(time_line);
  EXPECT_EQ(s.hud_right[3], "drawing 3.00 ms");
}

TEST(SceneBuilderTest, ScoreAndPauseShowAsTheBanner) {
  Overlay o;
  render::Scene s;
  o.paused = true;
  hud_lines(o, 0, 0, s);
  EXPECT_NE(s.banner.find("PAUSED"), std::string::npos);
  render::Scene t;
  o.score = "Score 87 / 100";
  hud_lines(o, 0, 0, t);
  EXPECT_EQ(t.banner, "Score 87 / 100");
}

}  // namespace
}  // namespace pourlab::view
