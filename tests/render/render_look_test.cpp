// The liquid's look (engine/render/fluid_pass.hpp; docs/rendering.md, "The liquid's look"):
// the fluid look joins a dense stream into one surface and keeps sparse drops apart, glints,
// shows a shallow liquid's bottom through its surface, and the beads stay the old picture;
// the fluid's box on the screen (no GL); and an empty glass standing on the floor has a
// clean bottom (no z-fighting speckle).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "golden_check.hpp"
#include "image_compare.hpp"
#include "render/frame_geometry.hpp"
#include "render/render.hpp"
#include "test_scenes.hpp"

namespace pourlab::render {
namespace {

using testing::Shapes;

class Look : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    context_ = make_offscreen_context().release();
    renderer_ = new Renderer(*context_);
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete context_;
  }
  static Image draw(const Scene& s, int w, int h, LiquidLook look = LiquidLook::fluid) {
    renderer_->set_liquid_look(look);
    renderer_->draw(s, w, h);
    renderer_->set_liquid_look(LiquidLook::fluid);
    return renderer_->read();
  }
  static Context* context_;
  static Renderer* renderer_;
};
Context* Look::context_ = nullptr;
Renderer* Look::renderer_ = nullptr;

constexpr int kW = 640, kH = 360;

// Where world point p lands in a picture (top row 0), from the frame's own matrices.
Eigen::Vector2f on_screen(const Scene& sc, const Eigen::Vector3f& p, int w, int h) {
  const FrameGeometry f = frame_geometry(sc, w, h);
  const Eigen::Vector4f c = f.view_projection * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
  return {(c.x() / c.w() * 0.5f + 0.5f) * static_cast<float>(w), (0.5f - c.y() / c.w() * 0.5f) * static_cast<float>(h)};
}

// A pixel the stream covers: it differs from the same frame without particles.
bool covered(const Image& with, const Image& without, int x, int y) {
  const auto a = with.at(x, y), b = without.at(x, y);
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(a[c]) - int(b[c])) > 30) return true;
  return false;
}
bool liquid(const std::array<std::uint8_t, 4>& p) { return p[2] > p[0] + 40; }

// The catch scene without its HUD (which covers the stream's top at 640x360).
Scene stream_scene(const Shapes& s, int particles, double cup_volume = 250) {
  Scene sc = testing::catch_scene(s, particles, cup_volume);
  sc.hud_left.clear();
  sc.hud_right.clear();
  return sc;
}

// Runs of stream pixels down the column under the tap (the stream's axis), from the row of
// height y_top to that of y_bottom: how many separate runs and what fraction of rows the
// stream covers. The stream of catch_scene falls from y 39.5 to the cup's surface.
struct Column {
  int runs = 0;
  double covered = 0;
};
Column stream_column(const Image& img, const Image& bare, const Scene& sc, float y_top, float y_bottom) {
  const Eigen::Vector2f a = on_screen(sc, {0, y_top, 0}, img.width, img.height);
  const Eigen::Vector2f b = on_screen(sc, {0, y_bottom, 0}, img.width, img.height);
  Column c;
  bool in = false;
  int rows = 0, hit = 0;
  for (int y = std::max(0, static_cast<int>(a.y())); y <= std::min(img.height - 1, static_cast<int>(b.y())); ++y) {
    const float t = (static_cast<float>(y) - a.y()) / (b.y() - a.y());
    const int x = static_cast<int>(std::lround(a.x() + t * (b.x() - a.x())));
    bool any = false;  // the stream wavers by half a centimetre: look a few pixels either side
    for (int dx = -3; dx <= 3; ++dx) any = any || covered(img, bare, std::clamp(x + dx, 0, img.width - 1), y);
    ++rows;
    hit += any;
    if (any && !in) ++c.runs;
    in = any;
  }
  c.covered = rows > 0 ? static_cast<double>(hit) / rows : 0;
  return c;
}

TEST_F(Look, ADenseStreamIsOneUnbrokenSurface) {
  Shapes s;
  const Scene sc = stream_scene(s, 2000);
  const Image img = draw(sc, kW, kH), bare = draw(stream_scene(s, 0), kW, kH);
  write_png(::testing::TempDir() + "/look_dense.png", img);
  const Column c = stream_column(img, bare, sc, 39, 17);  // above the cup's rim, in open air
  EXPECT_EQ(c.runs, 1) << "the stream should be one rope";
  EXPECT_GT(c.covered, 0.97);
}

TEST_F(Look, SparseDropsStayDrops) {
  Shapes s;
  const Scene sc = stream_scene(s, 20);  // 1.3 cm apart: separate drops
  const Image img = draw(sc, kW, kH), bare = draw(stream_scene(s, 0), kW, kH);
  write_png(::testing::TempDir() + "/look_sparse.png", img);
  const Column c = stream_column(img, bare, sc, 39.5, 17);
  EXPECT_GE(c.runs, 8) << "about one run per drop in the picture (10 of them below its top edge)";
  EXPECT_LT(c.covered, 0.7) << "gaps between the drops";
}

// The glint: a rope of water shows a highlight much lighter than its body colour, where
// the beads' shading of the same stream stays within its sphere sprites' modest highlight.
TEST_F(Look, TheStreamGlints) {
  Shapes s;
  const Scene sc = stream_scene(s, 2000);
  const Image img = draw(sc, kW, kH);
  const Eigen::Vector2f a = on_screen(sc, {0, 36, 0}, kW, kH), b = on_screen(sc, {0, 24, 0}, kW, kH);
  int glints = 0, body = 0;
  for (int y = std::max(0, static_cast<int>(a.y())); y <= static_cast<int>(b.y()); ++y)
    for (int x = static_cast<int>(a.x()) - 12; x <= static_cast<int>(a.x()) + 12; ++x) {
      const auto p = img.at(x, y);
      body += liquid(p);
      glints += p[0] > 150 && p[1] > 170 && p[2] > 200;  // near white, bluish
    }
  EXPECT_GT(body, 100);
  EXPECT_GT(glints, 5) << "no highlight on the stream";
}

// A resting surface takes the same material: over a shallow liquid the vessel's bottom shows
// through (lighter, less saturated), a deep one shows the liquid's colour.
TEST_F(Look, AShallowLiquidShowsItsBottomThroughTheSurface) {
  Shapes s;
  auto centre = [&](double volume) {
    Scene sc;
    VesselDraw cup;
    cup.shape = &s.cup;
    cup.pose.position = {0, 10, 0};
    cup.volume = volume;
    cup.level = s.cup.level({}, volume);
    cup.mix = {1.0};
    sc.vessels.push_back(cup);
    sc.camera = {{0, 40, 14}, {0, 10, 0}, 40};
    sc.floor = {0, {0, 0}, 40};
    const Image img = draw(sc, 400, 300);
    return img.at(200, 160);
  };
  const auto shallow = centre(10), deep = centre(500);
  EXPECT_GT(deep[2] - deep[0], shallow[2] - shallow[0] + 30) << "deep should be more saturated";
  EXPECT_GT(testing::luminance(shallow), testing::luminance(deep) + 20) << "shallow should be lighter";
}

// Where a stream falls behind a vessel's liquid, the liquid hides it: the composite writes and
// tests the stream's depth against the frame's.
TEST_F(Look, AStreamBehindALiquidIsHidden) {
  Shapes s;
  Scene sc = testing::catch_scene(s, 2000, 480);  // the cup nearly full: the stream ends at its surface
  const Image img = draw(sc, kW, kH);
  const Eigen::Vector2f below = on_screen(sc, {0, 7, 4.1f}, kW, kH);  // the cup's front wall, low down
  const auto p = img.at(static_cast<int>(below.x()), static_cast<int>(below.y()));
  const Image beads = draw(sc, kW, kH, LiquidLook::beads);
  const auto q = beads.at(static_cast<int>(below.x()), static_cast<int>(below.y()));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], q[c], 40) << "the cup's liquid, not the stream, is in front there";
}

// The beads look is the picture before the fluid look, pixel for pixel (its golden is the
// old catch_640x360).
TEST_F(Look, BeadsMatchTheirGolden) {
  Shapes s;
  testing::expect_golden(draw(testing::catch_scene(s, 2000), kW, kH, LiquidLook::beads), "catch_beads_640x360");
}

TEST_F(Look, SparseDropsMatchTheirGolden) {
  Shapes s;
  testing::expect_golden(draw(testing::catch_scene(s, 20), kW, kH), "fluid_sparse_640x360");
}

TEST_F(Look, ADenseStreamMatchesItsGolden) {
  Shapes s;
  Scene sc = testing::catch_scene(s, 10000);
  sc.camera = {{6, 30, 30}, {0, 24, 0}, 40};  // close to the stream: its surface in detail
  testing::expect_golden(draw(sc, kW, kH), "fluid_dense_640x360");
}

TEST_F(Look, TheLookCanBeSwitchedBackAndForth) {
  Shapes s;
  const Scene sc = testing::catch_scene(s, 500);
  const Image fluid = draw(sc, 320, 180), beads = draw(sc, 320, 180, LiquidLook::beads);
  EXPECT_NE(fluid.rgba, beads.rgba);
  EXPECT_EQ(draw(sc, 320, 180).rgba, fluid.rgba);
  EXPECT_EQ(draw(sc, 320, 180, LiquidLook::beads).rgba, beads.rgba);
  EXPECT_EQ(renderer_->liquid_look(), LiquidLook::fluid);
}

// Speckle in a crop: pixels whose luminance differs from the mean of their four neighbours
// by more than 6 (a smooth gradient, a soft shadow's edge, differ by 1-2).
double speckle(const Image& img, int cx, int cy, int half) {
  int n = 0, rough = 0;
  for (int y = cy - half; y <= cy + half; ++y)
    for (int x = cx - half; x <= cx + half; ++x) {
      const double m = (testing::luminance(img.at(x - 1, y)) + testing::luminance(img.at(x + 1, y)) +
                        testing::luminance(img.at(x, y - 1)) + testing::luminance(img.at(x, y + 1))) /
                       4;
      rough += std::abs(testing::luminance(img.at(x, y)) - m) > 6;
      ++n;
    }
  return static_cast<double>(rough) / n;
}

// An empty glass standing on the floor: its outer bottom lies in the floor's plane, and the
// glass drawn over the floor must not fight it (a speckled starburst of the bottom's fan).
// On the bare floor and on a set's counter top, with the bottom inside a grid cell.
TEST_F(Look, AnEmptyGlassOnTheFloorHasACleanBottom) {
  Shapes s;
  for (SetKind set : {SetKind::none, SetKind::lab}) {
    Scene sc;
    VesselDraw cup;
    cup.shape = &s.cup;
    cup.pose.position = {2.5, 6.2, 2.5};  // outer bottom at y = 0 (h 12, wall 0.2)
    sc.vessels.push_back(cup);
    sc.camera = {{2.5, 30, 24}, {2.5, 0, 2.5}, 40};
    sc.floor = {0, {0, 0}, 40};
    sc.set.kind = set;
    sc.set.back_z = -30;
    sc.set.front_z = 30;
    const Image img = draw(sc, 400, 300);
    write_png(::testing::TempDir() + "/look_glass_bottom_" + std::to_string(static_cast<int>(set)) + ".png", img);
    const Eigen::Vector2f c = on_screen(sc, {2.5f, 0, 2.5f}, 400, 300);
    sc.vessels.clear();
    const Image bare = draw(sc, 400, 300);
    const int cx = static_cast<int>(c.x()), cy = static_cast<int>(c.y());
    EXPECT_LT(speckle(img, cx, cy, 14), speckle(bare, cx, cy, 14) + 0.01)
        << "set " << static_cast<int>(set) << ": the glass's bottom is speckled";
  }
}

TEST(FluidGeometry, TheBoxHoldsEveryParticlesSplat) {
  Shapes s;
  const Scene sc = testing::catch_scene(s, 3000);
  const FrameGeometry f = frame_geometry(sc, kW, kH);
  const FluidGeometry& g = f.fluid;
  ASSERT_FALSE(g.empty());
  EXPECT_FLOAT_EQ(g.radius, static_cast<float>(sc.particle_radius) * kFluidSplatScale);
  for (const auto& p : sc.particles) {
    const Eigen::Vector4f c = f.view_projection * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
    const float x = (c.x() / c.w() * 0.5f + 0.5f) * kW, y = (c.y() / c.w() * 0.5f + 0.5f) * kH;
    const float r = g.radius_px / c.w();
    // (The box is cut to the frame: the stream's top is above the picture.)
    EXPECT_LE(g.x0, std::max(0.0f, x - r));
    EXPECT_GE(g.x1, std::min(static_cast<float>(kW), x + r));
    EXPECT_LE(g.y0, std::max(0.0f, y - r));
    EXPECT_GE(g.y1, std::min(static_cast<float>(kH), y + r));
  }
  EXPECT_LT(g.x1 - g.x0, kW / 4) << "a stream's box, not the whole frame";
  EXPECT_EQ(g.thin_stride, 1);
  EXPECT_EQ(g.thin_count, 3000);
}

TEST(FluidGeometry, NoParticlesNoBoxAndManyAreThinned) {
  Shapes s;
  EXPECT_TRUE(frame_geometry(testing::catch_scene(s, 0), kW, kH).fluid.empty());
  const FluidGeometry g = frame_geometry(testing::catch_scene(s, 100000), kW, kH).fluid;
  EXPECT_LE(g.thin_count, kFluidThicknessSplats);
  EXPECT_GE(g.thin_count * g.thin_stride, 100000);
  Scene behind = testing::catch_scene(s, 100);
  behind.camera = {{0, 20, -60}, {0, 20, -120}, 40};  // looking away from the stream
  EXPECT_TRUE(frame_geometry(behind, kW, kH).fluid.empty());
}

}  // namespace
}  // namespace pourlab::render
