// Stereo and head-coupled viewing (docs/rendering.md, "Stereo"): the eyes' off-axis
// frusta as geometry (no GL), the parallax of real pictures against p = e d / (D + d), and
// the anaglyph and side-by-side frames against their goldens.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "golden_check.hpp"
#include "render/frame_geometry.hpp"
#include "render/render.hpp"
#include "render/stereo_view.hpp"
#include "test_scenes.hpp"

namespace pourlab::render {
namespace {

// Looking straight along -z at the origin from 60 cm, so the screen's frame is the world's.
Camera straight_camera() { return {{0, 0, 60}, {0, 0, 0}, 40}; }

StereoView viewer(StereoMode mode) {
  StereoView v;
  v.mode = mode;
  return v;  // the documented defaults: 6.3 cm, a 53.1 x 29.9 cm screen at 60 cm
}

// Where a world point lands for one eye, in real cm on the screen (x right, y up, origin the
// screen's centre).
Eigen::Vector2d on_screen(const EyeCamera& c, const StereoView& v, const Eigen::Vector3d& p) {
  const Eigen::Vector4f q = c.projection * c.view * Eigen::Vector4f(p.cast<float>().x(), p.cast<float>().y(),
                                                                    p.cast<float>().z(), 1.0f);
  return {0.5 * v.screen_width_cm * q.x() / q.w(), 0.5 * v.screen_height_cm * q.y() / q.w()};
}

TEST(StereoGeometry, APointOnTheScreensPlaneHasNoParallax) {
  const Camera cam = straight_camera();
  const StereoView v = viewer(StereoMode::anaglyph);
  const double s = stereo_scale(cam, v);
  const EyeCamera l = eye_camera(cam, v, Eye::left, 0.5f, 2000.0f);
  const EyeCamera r = eye_camera(cam, v, Eye::right, 0.5f, 2000.0f);
  for (const Eigen::Vector2d& real : {Eigen::Vector2d(0, 0), Eigen::Vector2d(-20, 10), Eigen::Vector2d(25, -14)}) {
    const Eigen::Vector3d p(real.x() * s, real.y() * s, 0);
    EXPECT_NEAR((on_screen(l, v, p) - on_screen(r, v, p)).norm(), 0.0, 1e-4);
    // ...and it is where it is on the real screen.
    EXPECT_NEAR((on_screen(l, v, p) - real).norm(), 0.0, 1e-3);
  }
}

TEST(StereoGeometry, AtDepthDTheParallaxIsEDOverDPlusD) {
  const Camera cam = straight_camera();
  StereoView v = viewer(StereoMode::anaglyph);
  for (double e : {6.3, 4.0}) {
    v.eye_separation_cm = e;
    const double s = stereo_scale(cam, v);
    const EyeCamera l = eye_camera(cam, v, Eye::left, 0.5f, 2000.0f);
    const EyeCamera r = eye_camera(cam, v, Eye::right, 0.5f, 2000.0f);
    for (double d : {10.0, 30.0, 100.0, -20.0}) {  // behind the screen, and in front (crossed)
      const Eigen::Vector3d p(3 * s, -2 * s, -d * s);
      const double parallax = on_screen(r, v, p).x() - on_screen(l, v, p).x();
      EXPECT_NEAR(parallax, e * d / (v.viewing_distance_cm + d), 1e-3) << "e " << e << " d " << d;
      EXPECT_NEAR(on_screen(r, v, p).y() - on_screen(l, v, p).y(), 0.0, 1e-4);
    }
  }
}

TEST(StereoGeometry, EachEyeLooksAlongTheCamerasAxisThroughTheScreensEdges) {
  Camera cam{{4, 36, 52}, {6, 11, -2}, 40};  // the catch scene's, looking down
  const StereoView v = viewer(StereoMode::side_by_side);
  const double s = stereo_scale(cam, v);
  const EyeCamera l = eye_camera(cam, v, Eye::left, 0.5f, 2000.0f);
  const EyeCamera r = eye_camera(cam, v, Eye::right, 0.5f, 2000.0f);
  // Parallel axes: the same rotation; the eyes apart by e (scaled) along the screen's x.
  const Eigen::Matrix3f lr = l.view.block<3, 3>(0, 0), rr = r.view.block<3, 3>(0, 0);
  EXPECT_TRUE(lr.isApprox(rr));
  EXPECT_NEAR((l.eye - r.eye).norm(), 6.3 * s, 1e-3);
  const Eigen::Vector3f right = l.view.block<1, 3>(0, 0).transpose();
  EXPECT_NEAR(std::abs((r.eye - l.eye).normalized().dot(right)), 1.0, 1e-5);
  // The centre eye at the viewing distance (scaled) straight in front of the target.
  const EyeCamera c = eye_camera(cam, v, Eye::centre, 0.5f, 2000.0f);
  EXPECT_NEAR((c.eye.cast<double>() - cam.target).norm(), 60 * s, 1e-3);
  // The screen's corners are the frustum's corners for both eyes.
  const Eigen::Vector3f up = l.view.block<1, 3>(1, 0).transpose();
  const Eigen::Vector3f t = cam.target.cast<float>();
  for (const EyeCamera* e : {&l, &r}) {
    for (int sx : {-1, 1}) {
      for (int sy : {-1, 1}) {
        const Eigen::Vector3f p = t + right * float(sx * 0.5 * v.screen_width_cm * s) +
                                  up * float(sy * 0.5 * v.screen_height_cm * s);
        const Eigen::Vector4f q = e->projection * e->view * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
        EXPECT_NEAR(q.x() / q.w(), sx, 1e-4);
        EXPECT_NEAR(q.y() / q.w(), sy, 1e-4);
      }
    }
  }
}

TEST(StereoGeometry, AHeadMovedLeftShiftsTheViewAsTheGeometrySays) {
  // Through a window: a point on the glass stays, one behind it follows the head part of
  // the way, one in front moves the other way. On the screen, x = h + (p - h) z / (z + d)
  // for a head at (h, 0, z) and a point at p across and d behind.
  const Camera cam = straight_camera();
  StereoView v = viewer(StereoMode::off);
  const double s = stereo_scale(cam, v);
  for (double hx : {0.0, -15.0, 10.0}) {
    v.head = Eigen::Vector3d(hx, 0, 70);
    const EyeCamera c = eye_camera(cam, v, Eye::centre, 0.5f, 2000.0f);
    for (double d : {0.0, 40.0, -25.0}) {
      const double px = 5;
      const Eigen::Vector3d p(px * s, 0, -d * s);
      EXPECT_NEAR(on_screen(c, v, p).x(), hx + (px - hx) * 70 / (70 + d), 1e-3) << "head " << hx << " d " << d;
    }
  }
  // A head at or behind the screen's plane (a glitch) is held in front of it: finite.
  v.head = Eigen::Vector3d(0, 0, -3);
  const EyeCamera c = eye_camera(cam, v, Eye::centre, 0.5f, 2000.0f);
  EXPECT_TRUE(c.projection.allFinite());
  EXPECT_NEAR((c.eye.cast<double>() - cam.target).norm(), kNearestHeadCm * s, 1e-3);
}

TEST(StereoGeometry, OffIsTheCamerasOwnPicture) {
  testing::Shapes shapes;
  const Scene mono = testing::catch_scene(shapes, 100);
  const FrameGeometry f = frame_geometry(mono, 640, 360);
  EXPECT_EQ(f.stereo, StereoMode::off);
  EXPECT_TRUE(f.view.isApprox(look_at(mono.camera.eye.cast<float>(), mono.camera.target.cast<float>())));
  EXPECT_FALSE(mono.stereo.active());
  Scene stereo = mono;
  stereo.stereo.mode = StereoMode::anaglyph;
  const FrameGeometry g = frame_geometry(stereo, 640, 360);
  EXPECT_EQ(g.triangles.size(), f.triangles.size());
  EXPECT_FALSE(g.eyes[0].eye.isApprox(g.eyes[1].eye));
}

// Bright droplets (sphere sprites, which face each eye the same way) on a dark, empty stage,
// 4 cm right of the screen's centre at real depth d behind it, at the given real heights.
Scene droplets_scene(const StereoView& v, double depth_cm, const std::vector<double>& heights_cm) {
  Scene sc;
  sc.camera = straight_camera();
  sc.stereo = v;
  const double s = stereo_scale(sc.camera, v);
  sc.kind_colours = {{1, 1, 1}};
  for (double y : heights_cm) {
    sc.particles.emplace_back(static_cast<float>(4 * s), static_cast<float>(y * s), static_cast<float>(-depth_cm * s));
    sc.kinds.push_back(0);
  }
  sc.particle_radius = 0.6;
  sc.floor = {-2000.0, {0, 0}, 0.01};  // out of sight
  sc.level.shown = false;
  return sc;
}

// One droplet at the centre's height.
Scene beacon_scene(const StereoView& v, double depth_cm) { return droplets_scene(v, depth_cm, {0.0}); }

// A column of droplets, each touching the next, from 5 cm below the centre to 5 cm above:
// the stream the fluid look draws as one rope.
Scene column_scene(const StereoView& v, double depth_cm) {
  std::vector<double> heights;
  for (int k = -20; k <= 20; ++k) heights.push_back(0.25 * k);
  return droplets_scene(v, depth_cm, heights);
}

// Where a point 4 cm right of the screen's centre at real depth d behind it lands for the eye
// at ex (real cm across): ex + (4 - ex) D / (D + d), in pixels of a picture w wide.
double column_px(const StereoView& v, double ex, double d, int w) {
  const double x = ex + (4 - ex) * v.viewing_distance_cm / (v.viewing_distance_cm + d);
  return (x / v.screen_width_cm + 0.5) * w;
}

TEST(StereoGeometry, EachEyeHasTheFluidBoxOfItsOwnView) {
  const int w = 1280, h = 720;
  for (StereoMode mode : {StereoMode::anaglyph, StereoMode::side_by_side}) {
    const StereoView v = viewer(mode);
    const double d = 90;
    const FrameGeometry f = frame_geometry(column_scene(v, d), w, h);
    const int eye_w = mode == StereoMode::side_by_side ? w / 2 : w;
    for (int i = 0; i < 2; ++i) {
      const FluidGeometry& g = f.eye_fluid[static_cast<std::size_t>(i)];
      ASSERT_FALSE(g.empty()) << "eye " << i;
      // The box is around that eye's column (the sprite's radius and a margin either side),
      // on that eye's picture.
      const double centre = column_px(v, (i == 0 ? -0.5 : 0.5) * v.eye_separation_cm, d, eye_w);
      EXPECT_NEAR(0.5 * (g.x0 + g.x1), centre, 1.5) << "eye " << i << " mode " << static_cast<int>(mode);
      EXPECT_LT(g.x1 - g.x0, 40) << "eye " << i;
      EXPECT_LE(g.x1, eye_w);
      EXPECT_EQ(g.y0, f.fluid.y0);  // the eyes are apart across, not up
      EXPECT_EQ(g.thin_count, f.fluid.thin_count);
    }
  }
  // Mono has no eyes' boxes.
  Scene mono = column_scene(viewer(StereoMode::off), 90);
  EXPECT_TRUE(frame_geometry(mono, w, h).eye_fluid[0].empty());
}

// --- pictures ---

// The mean x (pixel centres) of the pixels of [x0, x1) whose channel c is over 100 (the
// background is 43-59).
double bright_centre_x(const Image& im, int channel, int x0, int x1) {
  double sum = 0, n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = x0; x < x1; ++x)
      if (im.at(x, y)[static_cast<std::size_t>(channel)] > 100) {
        sum += x + 0.5;
        n += 1;
      }
  return n > 0 ? sum / n : -1;
}

// The parallax tests run in both looks: each eye draws the droplet in the frame's look.
class StereoPictures : public ::testing::TestWithParam<LiquidLook> {};

TEST_P(StereoPictures, AnaglyphParallaxIsZeroOnTheScreenAndEDOverDPlusDBehindIt) {
  auto ctx = make_offscreen_context();
  Renderer r(*ctx);
  r.set_liquid_look(GetParam());
  const StereoView v = viewer(StereoMode::anaglyph);
  const int w = 1280, h = 720;
  for (double d : {0.0, 30.0, 90.0}) {
    r.draw(beacon_scene(v, d), w, h);
    const Image im = r.read();
    const double left = bright_centre_x(im, 0, 0, w);   // red: the left eye
    const double right = bright_centre_x(im, 1, 0, w);  // green: the right eye
    ASSERT_GT(left, 0) << "d " << d;
    ASSERT_GT(right, 0) << "d " << d;
    const double expected_px = v.eye_separation_cm * d / (v.viewing_distance_cm + d) * w / v.screen_width_cm;
    EXPECT_NEAR(right - left, expected_px, 1.5) << "d " << d << " cm";
  }
}

TEST_P(StereoPictures, SideBySideParallaxInEachHalf) {
  auto ctx = make_offscreen_context();
  Renderer r(*ctx);
  r.set_liquid_look(GetParam());
  const StereoView v = viewer(StereoMode::side_by_side);
  const int w = 1280, h = 720;
  for (double d : {0.0, 30.0}) {
    r.draw(beacon_scene(v, d), w, h);
    const Image im = r.read();
    const double left = bright_centre_x(im, 0, 0, w / 2);
    const double right = bright_centre_x(im, 0, w / 2, w) - w / 2;
    ASSERT_GT(left, 0);
    ASSERT_GT(right, 0);
    // Each eye's picture is the whole screen squeezed into half the width.
    const double expected_px = v.eye_separation_cm * d / (v.viewing_distance_cm + d) * (w / 2) / v.screen_width_cm;
    EXPECT_NEAR(right - left, expected_px, 1.0) << "d " << d << " cm";
    // 4 cm right of the centre on the real screen, at the screen's plane.
    if (d == 0) {
      EXPECT_NEAR(left, (4 / v.screen_width_cm + 0.5) * (w / 2), 1.0);
    }
  }
}

// The fluid look's stream in both eyes of an anaglyph: the left eye's rope in red where that
// eye sees the column, the right eye's in green and blue where it does, each the column's
// whole height. A fluid pass that lost the right eye's colour mask would write red there too
// (the red rope's centre pulled towards the right eye's), one that kept it on its own targets
// would leave the right eye's depth target red-less (no rope in green at all), and a box made
// for the centre view would cut each eye's rope off at its side.
TEST_P(StereoPictures, TheStreamIsDrawnInEachEyeAtItsParallax) {
  auto ctx = make_offscreen_context();
  Renderer r(*ctx);
  r.set_liquid_look(GetParam());
  const StereoView v = viewer(StereoMode::anaglyph);
  const int w = 1280, h = 720;
  const double d = 90;
  r.draw(column_scene(v, d), w, h);
  const Image im = r.read();
  const double left_px = column_px(v, -0.5 * v.eye_separation_cm, d, w);
  const double right_px = column_px(v, 0.5 * v.eye_separation_cm, d, w);
  ASSERT_GT(right_px - left_px, 80);  // the ropes apart by far more than their width
  EXPECT_NEAR(bright_centre_x(im, 0, 0, w), left_px, 1.5);
  EXPECT_NEAR(bright_centre_x(im, 1, 0, w), right_px, 1.5);
  EXPECT_NEAR(bright_centre_x(im, 2, 0, w), right_px, 1.5);
  // Each rope spans the column's height: 10 cm of a 29.9 cm screen, 240 rows, less the
  // sprites' soft ends.
  auto rows = [&](int channel, double centre) {
    int n = 0;
    for (int y = 0; y < h; ++y) {
      bool lit = false;
      for (int x = static_cast<int>(centre) - 12; x <= static_cast<int>(centre) + 12; ++x)
        lit = lit || im.at(x, y)[static_cast<std::size_t>(channel)] > 100;
      n += lit ? 1 : 0;
    }
    return n;
  };
  const double column_rows = 10 / v.screen_height_cm * h * v.viewing_distance_cm / (v.viewing_distance_cm + d);
  EXPECT_GT(rows(0, left_px), 0.9 * column_rows);
  EXPECT_GT(rows(1, right_px), 0.9 * column_rows);
  EXPECT_LT(rows(0, left_px), 1.2 * column_rows);
  // ...and nothing of the other eye's rope in each eye's channel.
  EXPECT_EQ(rows(0, right_px), 0);
  EXPECT_EQ(rows(1, left_px), 0);
}

INSTANTIATE_TEST_SUITE_P(Looks, StereoPictures, ::testing::Values(LiquidLook::fluid, LiquidLook::beads),
                         [](const ::testing::TestParamInfo<LiquidLook>& i) {
                           return std::string(i.param == LiquidLook::fluid ? "fluid" : "beads");
                         });

// The two looks draw different stereo pictures (each eye's falling liquid is in the look).
TEST(StereoLooks, EachEyesStreamIsInTheFramesLook) {
  auto ctx = make_offscreen_context();
  Renderer r(*ctx);
  const Scene sc = column_scene(viewer(StereoMode::anaglyph), 30);
  r.draw(sc, 640, 360);
  const Image fluid = r.read();
  r.set_liquid_look(LiquidLook::beads);
  r.draw(sc, 640, 360);
  EXPECT_NE(r.read().rgba, fluid.rgba);
}

TEST(StereoMono, AStereoRendererStillDrawsMonoAsBefore) {
  testing::Shapes shapes;
  auto ctx = make_offscreen_context();
  Renderer a(*ctx);
  Scene mono = testing::catch_scene(shapes, 2000);
  a.draw(mono, 320, 180);
  const Image first = a.read();
  Scene st = mono;
  st.stereo.mode = StereoMode::anaglyph;
  a.draw(st, 320, 180);
  a.draw(mono, 320, 180);
  EXPECT_EQ(a.read().rgba, first.rgba);
}

class GoldenStereo : public ::testing::TestWithParam<StereoMode> {};

TEST_P(GoldenStereo, MatchTheCommittedPicture) {
  testing::Shapes shapes;
  auto ctx = make_offscreen_context();
  Renderer r(*ctx);
  Scene sc = testing::catch_scene(shapes, 2000);
  sc.stereo.mode = GetParam();
  r.draw(sc, 640, 360);
  testing::expect_golden(r.read(), GetParam() == StereoMode::anaglyph ? "stereo_anaglyph_640x360"
                                                                      : "stereo_side_by_side_640x360");
}

INSTANTIATE_TEST_SUITE_P(Modes, GoldenStereo, ::testing::Values(StereoMode::anaglyph, StereoMode::side_by_side));

}  // namespace
}  // namespace pourlab::render
