// game/view without a window: the options, the headless and offscreen Displays (snapshot,
// frames), and the scene built from a real liquid world.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/errors.hpp"
#include "liquid/liquid.hpp"
#include "view/scene_builder.hpp"
#include "view/ui_words.hpp"
#include "view/video_writer.hpp"
#include "view/view.hpp"
#include "view/window_input.hpp"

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

TEST(WrapText, WrapsAtSpacesEndsAtNewlinesAndCutsWordsWiderThanThePanel) {
  EXPECT_EQ(wrap_text("pour to the mark slowly", 11), (std::vector<std::string>{"pour to the", "mark slowly"}));
  EXPECT_EQ(wrap_text("one\ntwo three", 20), (std::vector<std::string>{"one", "two three"}));
  EXPECT_EQ(wrap_text("at /a/very/long/path.lua:3: x", 10),
            (std::vector<std::string>{"at", "/a/very/lo", "ng/path.lu", "a:3: x"}));
  EXPECT_TRUE(wrap_text("", 10).empty());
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

// --liquid-look: fluid by default, beads on request, anything else refused naming the option.
TEST(DisplayOptionsTest, LiquidLookIsFluidOrBeads) {
  EXPECT_EQ(parse({}).liquid_look, render::LiquidLook::fluid);
  EXPECT_EQ(parse({"--liquid-look", "beads"}).liquid_look, render::LiquidLook::beads);
  EXPECT_EQ(parse({"--liquid-look", "fluid"}).liquid_look, render::LiquidLook::fluid);
  for (const char* bad : {"water", "Beads ", "1"}) {
    try {
      parse({"--liquid-look", bad});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const CLI::ParseError& e) {
      EXPECT_NE(std::string(e.what()).find("--liquid-look"), std::string::npos) << e.what();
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

// A menu card's picture (Display::picture): the world alone at the size asked for, drawn
// offscreen whatever the display shows; nothing headless. The snapshot after it is the same
// as without it (the picture leaves the display's own frame alone).
TEST(DisplayTest, APictureIsTheWorldAloneAtItsSizeAndLeavesTheFramesAlone) {
  const auto w = cup_world();
  Overlay hud;
  hud.title = "Catch";
  hud.held = 0;
  hud.marks.push_back({0, 300, "300 ml"});
  DisplayOptions headless;
  headless.mode = DisplayMode::offscreen;
  EXPECT_EQ(Display::open(headless)->picture(w, hud, 160, 90), nullptr);

  DisplayOptions o = headless;
  o.width = 320;
  o.height = 240;
  o.snapshot = ::testing::TempDir() + "/view_picture_after.png";
  auto d = Display::open(o);
  const auto pic = d->picture(w, hud, 160, 90);
  ASSERT_NE(pic, nullptr);
  EXPECT_EQ(pic->width, 160);
  EXPECT_EQ(pic->height, 90);
  int blue = 0;
  for (int y = 0; y < pic->height; ++y)
    for (int x = 0; x < pic->width; ++x) {
      const auto p = pic->at(x, y);
      blue += p[2] > 120 && p[2] > p[0] + 60;
    }
  EXPECT_GT(blue, 40) << "the cup's liquid and the stream should be in the picture";
  d->close(w, hud);
  const auto after = render::read_png(o.snapshot);

  o.snapshot = ::testing::TempDir() + "/view_picture_none.png";
  auto plain = Display::open(o);
  plain->close(w, hud);
  const auto before = render::read_png(o.snapshot);
  ASSERT_EQ(after.width, 320);
  EXPECT_EQ(after.rgba, before.rgba);
}

TEST(SceneBuilderTest, APicturesSceneHasNoTwoDLayerAndNoLabels) {
  const auto w = cup_world();
  Overlay o;
  o.title = "Catch";
  o.instruction = "Catch it.";
  o.held = 0;
  o.bubble_level = true;
  o.marks.push_back({0, 150, "150 ml"});
  o.graduations.push_back({0, 50});
  o.keys = "esc: menu";
  o.input_kind = "demo";
  o.set = "lab";
  const render::Scene s = picture_scene(w, o);
  EXPECT_EQ(s.vessels.size(), 1u);
  EXPECT_FALSE(s.particles.empty());
  ASSERT_EQ(s.marks.size(), 1u);
  EXPECT_TRUE(s.marks[0].label.empty());
  ASSERT_EQ(s.graduations.size(), 1u);
  for (const auto& l : s.graduations[0].labels) EXPECT_TRUE(l.empty());
  EXPECT_EQ(s.set.kind, render::SetKind::lab);
  EXPECT_TRUE(s.hud_left.empty() && s.hud_right.empty() && s.banner.empty() && s.footer.empty() && s.tag.empty());
  EXPECT_FALSE(s.level.shown);
  EXPECT_FALSE(s.card.has_value());
  EXPECT_EQ(s.camera.eye, frame_camera(w).eye);
}

// --antialias multisamples every edge: the same frame, drawn with it, has the same content
// but softer silhouettes -- more pixels between the floor and the glass' colours.
TEST(DisplayTest, AntialiasSoftensEdgesOfTheSameFrame) {
  EXPECT_TRUE(parse({"--antialias"}).antialias);
  EXPECT_FALSE(parse({}).antialias);
  const auto w = cup_world();
  Overlay hud;
  auto snap = [&](bool aa) {
    DisplayOptions o;
    o.mode = DisplayMode::offscreen;
    o.antialias = aa;
    o.snapshot = ::testing::TempDir() + (aa ? "/view_aa.png" : "/view_plain.png");
    o.width = 320;
    o.height = 240;
    Display::open(o)->close(w, hud);
    return render::read_png(o.snapshot);
  };
  const auto plain = snap(false), smooth = snap(true);
  ASSERT_EQ(plain.width, smooth.width);
  long differ = 0, total = 0;
  double mean_plain = 0, mean_smooth = 0;
  for (int y = 0; y < plain.height; ++y)
    for (int x = 0; x < plain.width; ++x) {
      const auto a = plain.at(x, y), b = smooth.at(x, y);
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
      differ += d > 8;
      mean_plain += a[0] + a[1] + a[2];
      mean_smooth += b[0] + b[1] + b[2];
      ++total;
    }
  EXPECT_GT(differ, 50) << "multisampling must change the edges";
  EXPECT_LT(differ, total / 10) << "... and only the edges";
  EXPECT_NEAR(mean_plain / static_cast<double>(total), mean_smooth / static_cast<double>(total), 3.0) << "the same picture on the whole";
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
  if (std::getenv("DISPLAY") == nullptr) {
    EXPECT_THROW(Display::open(win), InputError);
  }
}

// ffprobe beside ffmpeg (Debian's ffmpeg package installs both), or empty.
std::string find_ffprobe() {
  const std::string ffmpeg = find_ffmpeg();
  if (ffmpeg.empty()) return {};
  const std::string probe = fs::path(ffmpeg).parent_path() / "ffprobe";
  return fs::exists(probe) ? probe : std::string();
}

// "width,height,frames" of the video stream of `file`, counted by decoding it.
std::string probe(const std::string& file) {
  const std::string cmd = find_ffprobe() + " -v error -count_frames -select_streams v:0 "
                          "-show_entries stream=width,height,nb_read_frames -of csv=p=0 '" +
                          file + "'";
  std::FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return "popen failed";
  char buf[256] = {0};
  std::string out;
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

render::Image gradient(int w, int h, int frame) {
  render::Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* px = img.rgba.data() + (static_cast<std::size_t>(y) * w + x) * 4;
      px[0] = static_cast<std::uint8_t>((x * 4 + frame * 8) & 0xff);
      px[1] = static_cast<std::uint8_t>(y * 4);
      px[2] = 128;
      px[3] = 255;
    }
  return img;
}

#define SKIP_WITHOUT_FFMPEG()                                                        \
  if (find_ffmpeg().empty() || find_ffprobe().empty())                               \
  GTEST_SKIP() << "ffmpeg/ffprobe not installed (tools/packages.txt lists ffmpeg)"

TEST(VideoTest, WritesEveryFrameAtItsSize) {
  SKIP_WITHOUT_FFMPEG();
  const std::string out = ::testing::TempDir() + "/writer.mp4";
  fs::remove(out);
  {
    VideoWriter v(out, 96, 64, 60);
    for (int i = 0; i < 12; ++i) v.write(gradient(96, 64, i));
    EXPECT_EQ(v.frames(), 12);
    v.finish();
  }
  EXPECT_EQ(probe(out), "96,64,12");
}

TEST(VideoTest, OddSidesAreRoundedDownToEven) {
  SKIP_WITHOUT_FFMPEG();
  const std::string out = ::testing::TempDir() + "/odd.mp4";
  VideoWriter v(out, 65, 33, 30);
  for (int i = 0; i < 3; ++i) v.write(gradient(65, 33, i));
  v.finish();
  EXPECT_EQ(probe(out), "64,32,3");  // yuv420p needs even sides
}

TEST(VideoTest, TheDisplayWritesAVideoOfTheWorld) {
  SKIP_WITHOUT_FFMPEG();
  DisplayOptions o;
  o.mode = DisplayMode::offscreen;
  o.video = ::testing::TempDir() + "/display.mp4";
  o.width = 160;
  o.height = 90;
  fs::remove(o.video);
  const auto w = cup_world();
  {
    auto d = Display::open(o);
    EXPECT_TRUE(d->wants_frame());
    for (int i = 0; i < 20; ++i) d->present(w, Overlay{});
    d->close(w, Overlay{});
  }
  EXPECT_EQ(probe(o.video), "160,90,20");
}

// ffmpeg that cannot write its output quits early; we must report that as an InputError
// naming the file and ffmpeg's reason -- not die of SIGPIPE (which would end this test
// binary) or hang.
void expect_video_error(const std::string& out, const std::string& ffmpeg_says) {
  try {
    VideoWriter v(out, 320, 240, 60);
    for (int i = 0; i < 200; ++i) v.write(gradient(320, 240, i));  // 61 MB: more than any buffer
    v.finish();
    FAIL() << out << ": no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--video " + out), std::string::npos) << m;
    EXPECT_NE(m.find(ffmpeg_says), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << "one line: " << m;
  }
}

TEST(VideoTest, FfmpegFailingIsAnInputErrorNotADeath) {
  SKIP_WITHOUT_FFMPEG();
  expect_video_error("/proc/no-such-dir/out.mp4", "No such file or directory");
  expect_video_error(::testing::TempDir() + "/out.not-a-container", "format");
}

TEST(VideoTest, BadFramesAndAMissingFfmpegAreInputErrors) {
  EXPECT_THROW(VideoWriter("x.mp4", 64, 48, 60, "/nonexistent/ffmpeg"), InputError);
  SKIP_WITHOUT_FFMPEG();
  VideoWriter v(::testing::TempDir() + "/size.mp4", 64, 48, 60);
  try {
    v.write(gradient(32, 48, 0));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("32x48"), std::string::npos) << e.what();
  }
}

TEST(SceneBuilderTest, DrawsWhatTheWorldHolds) {
  const auto w = cup_world();
  Overlay hud;
  hud.held = 0;
  hud.bubble_level = true;
  hud.marks = {{0, 300, "300 ml"}, {7, 10, "no such vessel"}};
  hud.time = 1.5;
  hud.time_limit = 60;
  const auto cam = frame_camera(w);
  const auto s = build_scene(w, hud, cam, frame_floor(w), 3.0, ViewToggles{false, true});
  const auto id = w.vessel_id(0);
  const auto st = w.vessel(id);
  ASSERT_EQ(s.vessels.size(), 1u);
  EXPECT_DOUBLE_EQ(s.vessels[0].volume, st.volume_cc);
  EXPECT_DOUBLE_EQ(s.vessels[0].level, st.level);
  EXPECT_TRUE(s.vessels[0].held);
  EXPECT_TRUE(s.level.shown);
  // Only where the task asks for it (its `bubble_level`; catch and carry_soup do, a pour not).
  hud.bubble_level = false;
  EXPECT_FALSE(build_scene(w, hud, cam, frame_floor(w), 3.0, ViewToggles{false, true}).level.shown);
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

TEST(SetLayout, TheCounterFitsAroundTheWorldWithASinkUnderTheTap) {
  const auto w = cup_world();
  const auto floor = frame_floor(w);
  EXPECT_EQ(fit_set(w, "", floor).kind, render::SetKind::none);
  EXPECT_EQ(fit_set(w, "kitchen", floor).kind, render::SetKind::kitchen);
  const render::SetDraw s = fit_set(w, "lab", floor);
  EXPECT_EQ(s.kind, render::SetKind::lab);
  // The cup (at z 0) and the tap (z 0) stand on the counter, its splashback behind the
  // tap's riser, and the picture's width is counter.
  const double r = w.shape(w.vessel_id(0)).radius();  // the cup's bounding radius
  EXPECT_GE(s.front_z, r);
  EXPECT_LE(s.front_z, r + 5.0);
  EXPECT_LE(s.back_z, -24.0);
  EXPECT_LE(s.x0, floor.centre.x() - 150);
  EXPECT_GE(s.x1, floor.centre.x() + 150);
  ASSERT_FALSE(s.sink.empty());
  EXPECT_LT(s.sink.x0, 0.0);
  EXPECT_GT(s.sink.x1, 0.0);
  EXPECT_LT(s.sink.z0, 0.0);
  EXPECT_GT(s.sink.z1, 0.0);
  EXPECT_GT(s.sink.z0, s.back_z);
  EXPECT_LT(s.sink.z1, s.front_z);
}

// The overlay's set reaches the picture (the task's `set`, through Display::present).
TEST(SceneBuilderTest, GraduationsAtTheHeightsThatHoldTheirVolumes) {
  const auto w = cup_world();
  const auto& shape = w.shape(w.vessel_id(0));
  const double capacity = shape.capacity(geometry::Orientation{});
  const auto g = graduation_draw(shape, 0, 50);
  const auto n = static_cast<std::size_t>(std::floor(capacity / 50));
  ASSERT_EQ(g.heights.size(), n);
  ASSERT_EQ(g.labels.size(), n);
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_NEAR(g.heights[k], shape.level({}, 50.0 * static_cast<double>(k + 1)), 1e-12);
    EXPECT_EQ(g.labels[k], k % 2 == 1 ? std::to_string(50 * (k + 1)) : "") << k;  // every 100 cc
  }
  EXPECT_EQ(graduation_draw(shape, 0, capacity / 3).labels[0], std::to_string(static_cast<int>(std::lround(capacity / 3))));
  // From the overlay into the scene, a missing vessel dropped.
  Overlay hud;
  hud.graduations = {{0, 100}, {5, 100}};
  const auto s = build_scene(w, hud, frame_camera(w), frame_floor(w), 0);
  ASSERT_EQ(s.graduations.size(), 1u);
  EXPECT_EQ(s.graduations[0].heights.size(), static_cast<std::size_t>(std::floor(capacity / 100)));
}

TEST(SetLayout, TheOverlaysSetIsDrawn) {
  const auto w = cup_world();
  std::vector<render::Image> pictures;
  for (const char* set : {"", "kitchen"}) {
    const fs::path out = fs::path(::testing::TempDir()) / (std::string("set_") + set + ".png");
    DisplayOptions o;
    o.mode = DisplayMode::offscreen;
    o.snapshot = out.string();
    o.width = 160;
    o.height = 90;
    Overlay hud;
    hud.set = set;
    auto d = Display::open(o);
    d->close(w, hud);
    pictures.push_back(render::read_png(out.string()));
  }
  ASSERT_EQ(pictures[0].rgba.size(), pictures[1].rgba.size());
  EXPECT_NE(pictures[0].rgba, pictures[1].rgba);
}

TEST(SceneBuilderTest, ScoreAndPauseShowAsTheBanner) {
  Overlay o;
  render::Scene s;
  o.paused = true;
  hud_lines(o, 0, 0, s);
  EXPECT_NE(s.banner.find("PAUSED"), std::string::npos);
  s.banner.clear();  // one Scene for both: a second one trips GCC 12's false -Wmaybe-uninitialized
  o.score = "Score 87 / 100";
  hud_lines(o, 0, 0, s);
  EXPECT_EQ(s.banner, "Score 87 / 100");
}

TEST(SceneBuilderTest, DeveloperFiguresOnlyWithF3AndControlsOnlyWithQuestionMark) {
  Overlay o;
  o.title = "Catch";
  o.input_kind = "mouse";
  o.debug = {"35825 frames, 2400 steps, 0.062 ms per step"};
  render::Scene plain;
  hud_lines(o, 1.0, 10, plain);
  EXPECT_TRUE(plain.hud_right.empty()) << "frame times are a developer's: F3 only";
  EXPECT_TRUE(plain.help.empty());
  EXPECT_TRUE(plain.tag.empty()) << "only the demo is tagged";
  render::Scene both;
  hud_lines(o, 1.0, 10, both, ViewToggles{true, true});
  ASSERT_FALSE(both.hud_right.empty());
  EXPECT_EQ(both.hud_right.back(), "35825 frames, 2400 steps, 0.062 ms per step");
  ASSERT_FALSE(both.help.empty());
  EXPECT_EQ(both.help[0], "Controls: mouse");
  EXPECT_EQ(both.help[1].rfind("left-drag\t", 0), 0u) << both.help[1];
  // A tracker's pose age joins the figures: its record's age plus this frame's drawing.
  EXPECT_TRUE(std::none_of(both.hud_right.begin(), both.hud_right.end(),
                           [](const std::string& l) { return l.rfind("pose age", 0) == 0; }));
  o.times.pose_age = 12.0;
  o.times.drawing = 3.0;
  render::Scene tracked;
  hud_lines(o, 1.0, 10, tracked, ViewToggles{false, true});
  EXPECT_NE(std::find(tracked.hud_right.begin(), tracked.hud_right.end(), "pose age 15.0 ms"), tracked.hud_right.end());
}

TEST(SceneBuilderTest, TheDemoIsTaggedACardReplacesThePanelAndALostInputIsABanner) {
  Overlay o;
  o.title = "Catch";
  o.input_kind = "demo";
  o.score = "80 / 100 passed";
  o.keys = "Enter: menu";
  o.card = render::Card{};
  o.card->headline = "Passed";
  render::Scene s;
  hud_lines(o, 0, 0, s);
  EXPECT_EQ(s.tag, "DEMO");
  ASSERT_TRUE(s.card.has_value());
  EXPECT_EQ(s.card->headline, "Passed");
  EXPECT_TRUE(s.hud_left.empty()) << "the card says what the panel would";
  EXPECT_TRUE(s.banner.empty()) << "the card carries the score";
  EXPECT_EQ(s.footer, "Enter: menu");

  Overlay lost;
  lost.title = "Catch";
  lost.input_kind = "tracker";
  lost.paused = true;
  lost.input_message = "tracker lost: no record for 0.5 s (is it plugged in?)";
  render::Scene l;
  hud_lines(lost, 0, 0, l);
  ASSERT_TRUE(l.alert.has_value()) << "a lost tracker is the alert banner";
  EXPECT_EQ(l.alert->headline, "Tracker lost");
  EXPECT_EQ(l.alert->reason, lost.input_message);
  EXPECT_NE(l.alert->note.find("glides"), std::string::npos) << l.alert->note;
  EXPECT_TRUE(l.banner.empty()) << "not one technical line, and not PAUSED under it";
  // In Japanese, and for a gamepad its own headline.
  lost.language = "ja";
  lost.input_kind = "gamepad";
  render::Scene j;
  hud_lines(lost, 0, 0, j);
  ASSERT_TRUE(j.alert.has_value());
  EXPECT_EQ(j.alert->headline, "ゲームパッドがありません");
  // Back: no banner.
  lost.input_message.clear();
  lost.paused = false;
  render::Scene back;
  hud_lines(lost, 0, 0, back);
  EXPECT_FALSE(back.alert.has_value());
  EXPECT_TRUE(back.banner.empty());
}

TEST(SceneBuilderTest, TheNextTapIsCuedDuringPlayOnly) {
  Overlay o;
  o.title = "Catch";
  o.next_tap = 1;
  o.next_tap_in = 2.6;
  o.time = 2.0;
  render::Scene s;
  hud_lines(o, 0, 0, s);
  EXPECT_EQ(s.tap_cue.tap, 1);
  EXPECT_EQ(s.tap_cue.label, "next in 2.6 s");
  EXPECT_GE(s.tap_cue.phase, 0);
  EXPECT_LT(s.tap_cue.phase, 1);
  o.language = "ja";
  render::Scene j;
  hud_lines(o, 0, 0, j);
  EXPECT_EQ(j.tap_cue.label, "次はこちら（2.6 秒後）");
  o.card = render::Card{};  // the start card or the result: no cue over it
  render::Scene c;
  hud_lines(o, 0, 0, c);
  EXPECT_EQ(c.tap_cue.tap, -1);
  o.card.reset();
  o.next_tap = -1;
  render::Scene none;
  hud_lines(o, 0, 0, none);
  EXPECT_EQ(none.tap_cue.tap, -1);
}

TEST(SceneBuilderTest, TheConsoleShowsThePrintedLinesOnlyWithF2) {
  Overlay o;
  o.title = "Catch";
  o.console = {"scripts/tasks/x.lua:12: level 3.5", "scripts/tasks/x.lua:12: level 3.6"};
  render::Scene plain;
  hud_lines(o, 1.0, 10, plain);
  EXPECT_TRUE(plain.console.empty()) << "hidden until F2";
  ViewToggles t;
  t.console = true;
  render::Scene shown;
  hud_lines(o, 1.0, 10, shown, t);
  EXPECT_EQ(shown.console, o.console);
  Overlay quiet;
  quiet.language = "ja";
  render::Scene none;
  hud_lines(quiet, 1.0, 10, none, t);
  ASSERT_EQ(none.console.size(), 1u) << "an open console with nothing printed says so";
  EXPECT_EQ(none.console[0], tr(Word::console_empty, "ja"));
}

TEST(ControlsHelp, JapaneseListsTheSameKeysInJapanese) {
  const auto en = controls_help("mouse", "en");
  const auto ja = controls_help("mouse", "ja");
  ASSERT_EQ(en.size(), ja.size());
  EXPECT_EQ(ja[0], "操作: マウス");
  for (std::size_t i = 0; i < en.size(); ++i) {
    EXPECT_EQ(en[i].empty(), ja[i].empty()) << i;
    if (!en[i].empty()) {
      EXPECT_NE(en[i], ja[i]) << i;
    }
  }
}

TEST(ControlsHelp, ListsTheTasksControlsWithTheirBindings) {
  const std::vector<task::ControlDecl> controls{{"done", true}, {"valve", false}};
  auto has = [](const std::vector<std::string>& lines, const std::string& line) {
    return std::find(lines.begin(), lines.end(), line) != lines.end();
  };
  const auto mouse = controls_help("mouse", "en", controls);
  EXPECT_TRUE(has(mouse, "b, middle button\thold: done"));
  EXPECT_TRUE(has(mouse, "] / [ (shift: faster), ctrl+wheel\topen / close: valve (0.02 a press)"));
  const auto pad = controls_help("gamepad", "en", controls);
  EXPECT_TRUE(has(pad, "X (or b)\thold: done"));
  EXPECT_TRUE(has(pad, "right trigger (or ] / [)\topen / close: valve (0.02 a press)"));
  EXPECT_TRUE(has(pad, "shoulder buttons\traise and lower the cup (the triggers turn the controls above)"));
  EXPECT_TRUE(has(controls_help("demo", "en", controls), "valve\tturned by the demo"));
  // Without controls the overlay is what it was (the start card's golden images hold).
  EXPECT_EQ(controls_help("mouse", "en", {}), controls_help("mouse"));
  EXPECT_EQ(controls_help("mouse", "en", controls).size(), controls_help("mouse").size() + 2);
}

TEST(ControlsHelp, EveryInputListsItsHandAndTheSharedKeys) {
  for (const std::string kind : {"mouse", "gamepad", "tracker", "demo", "replay"}) {
    const auto lines = controls_help(kind);
    ASSERT_GE(lines.size(), 7u) << kind;
    EXPECT_NE(lines[0].find(kind), std::string::npos) << kind;
    bool esc = false, help = false, debug = false, console = false;
    for (const auto& l : lines) {
      esc = esc || l.rfind("esc\t", 0) == 0;
      help = help || l.rfind("?\t", 0) == 0;
      debug = debug || l.rfind("F3\t", 0) == 0;
      console = console || l.rfind("F2\t", 0) == 0;
    }
    EXPECT_TRUE(esc && help && debug && console) << kind;
  }
}

TEST(WindowControls, TheGyroInputTurnsTheCupWithThePadAndSaysWhatIsMissing) {
  auto hand = std::make_shared<HandState>();
  auto input = make_gyro_input(hand, HandGains{});
  EXPECT_EQ(input->name(), "gyro");
  geometry::Pose cup;
  cup.position = {3, 12, 0};
  auto s = input->sample(0.01, cup);
  EXPECT_FALSE(s.valid);
  EXPECT_NE(s.message.find("no gamepad"), std::string::npos) << s.message;
  {
    std::lock_guard lock(hand->mutex);
    hand->gamepad_connected = true;  // a pad without motion sensors
  }
  s = input->sample(0.02, cup);
  EXPECT_FALSE(s.valid);
  EXPECT_NE(s.message.find("no gyroscope"), std::string::npos) << s.message;
  {
    std::lock_guard lock(hand->mutex);
    hand->motion_sensors = hand->attitude_known = true;
    // The pad tipped 30 degrees to the right (its top towards +x: about -z).
    hand->pad_attitude = Eigen::Quaterniond(Eigen::AngleAxisd(-30 * kDegree, Eigen::Vector3d::UnitZ()));
  }
  s = input->sample(0.03, cup);
  ASSERT_TRUE(s.valid) << s.message;
  EXPECT_NEAR(s.pose.orientation.theta, -30 * kDegree, 1e-9);
  EXPECT_NEAR(s.pose.orientation.phi, 0, 1e-9);
  EXPECT_EQ(s.pose.position.x(), 3);  // the sticks, not the tilt, move it
  EXPECT_EQ(s.pose.position.y(), 12);
  // The overlay lists the pad's own lines.
  const auto help = controls_help("gyro");
  EXPECT_NE(std::find(help.begin(), help.end(), tr(Word::gyro_tilt, "en")), help.end());
}

}  // namespace
}  // namespace pourlab::view

// The window's bindings of a task's controls and the hand-over, without a window: SDL events
// made by hand go through handle_event into the hand state the mouse input samples.
namespace pourlab::view {
namespace {

SDL_Event key_event(SDL_Keycode key, bool down, Uint16 mod = 0) {
  SDL_Event e{};
  e.type = down ? SDL_KEYDOWN : SDL_KEYUP;
  e.key.keysym.sym = key;
  e.key.keysym.mod = mod;
  return e;
}

TEST(WindowControls, KeysTurnTheAnalogControlAndHoldTheButton) {
  auto hand = std::make_shared<HandState>();
  Controls c;
  auto input = make_mouse_input(hand);
  input->declare_controls({{"done", true}, {"valve", false}});
  geometry::Pose at;
  for (int i = 0; i < 3; ++i) handle_event(key_event(SDLK_RIGHTBRACKET, true), *hand, HandGains{}, c);
  handle_event(key_event(SDLK_RIGHTBRACKET, true, KMOD_LSHIFT), *hand, HandGains{}, c);
  handle_event(key_event(SDLK_LEFTBRACKET, true), *hand, HandGains{}, c);
  handle_event(key_event(SDLK_b, true), *hand, HandGains{}, c);
  auto s = input->sample(0.01, at);
  ASSERT_EQ(s.controls.size(), 2u);
  EXPECT_EQ(s.controls[0], 1.0);                 // done: b held
  EXPECT_NEAR(s.controls[1], 0.02 * 3 + 0.1 - 0.02, 1e-12);  // valve: three presses, one with shift, one back
  handle_event(key_event(SDLK_b, false), *hand, HandGains{}, c);
  for (int i = 0; i < 20; ++i) handle_event(key_event(SDLK_LEFTBRACKET, true, KMOD_LSHIFT), *hand, HandGains{}, c);
  s = input->sample(0.02, at);
  EXPECT_EQ(s.controls[0], 0.0);
  EXPECT_EQ(s.controls[1], 0.0);                 // closed, not below
}

TEST(WindowControls, AHandOverReAnchorsTheMouseOnTheNewVessel) {
  auto hand = std::make_shared<HandState>();
  Controls c;
  auto input = make_mouse_input(hand);
  geometry::Pose cup;
  cup.position = {-10, 0, 0};
  input->sample(0.01, cup);
  SDL_Event drag{};
  drag.type = SDL_MOUSEMOTION;
  drag.motion.state = SDL_BUTTON_LMASK;
  drag.motion.xrel = 100;  // 5 cm to the right
  handle_event(drag, *hand, HandGains{}, c);
  EXPECT_NEAR(input->sample(0.02, cup).pose.position.x(), -5, 1e-9);
  geometry::Pose jar;
  jar.position = {24, 3, 0};
  input->re_anchor(jar);
  // The next sample is the jar where it stands: no jump to the hand's old place.
  const auto s = input->sample(0.03, jar);
  EXPECT_EQ(s.pose.position.x(), 24);
  EXPECT_EQ(s.pose.position.y(), 3);
  handle_event(drag, *hand, HandGains{}, c);
  EXPECT_NEAR(input->sample(0.04, jar).pose.position.x(), 29, 1e-9);  // and the hand carries it on
}

}  // namespace
}  // namespace pourlab::view
