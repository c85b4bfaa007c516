// Pixel probes that mean something: liquid up to the expected row for a known volume, the
// stream's shadow darker than the floor, a mark line at its height, a mix's colour, the
// dipped vessel's cut-out; and the CPU parts (clipping, the bubble level).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>
#include <numbers>

#include "image_compare.hpp"
#include "render/hud_build.hpp"
#include "render/mesh_build.hpp"
#include "render/render.hpp"
#include "test_scenes.hpp"

namespace pourlab::render {
namespace {

using testing::Shapes;

class Offscreen : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    context_ = make_offscreen_context().release();
    renderer_ = new Renderer(*context_);
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete context_;
  }
  static Image draw(const Scene& s, int w, int h) {
    renderer_->draw(s, w, h);
    return renderer_->read();
  }
  static Context* context_;
  static Renderer* renderer_;
};
Context* Offscreen::context_ = nullptr;
Renderer* Offscreen::renderer_ = nullptr;

constexpr int kW = 400, kH = 300;
constexpr double kFov = 40, kDist = 40;

// The cup alone, seen horizontally from eye height `eye_y`.
Scene side_view(const Shapes& s, double volume, double eye_y) {
  Scene sc;
  VesselDraw cup;
  cup.shape = &s.cup;
  cup.pose.position = {0, 10, 0};
  cup.volume = volume;
  cup.level = s.cup.level({}, volume);
  sc.vessels.push_back(cup);
  sc.camera = {{0, eye_y, kDist}, {0, eye_y, 0}, kFov};
  sc.floor = {0, {0, 0}, 40};
  return sc;
}

// The cup seen from above, so its surface fills the middle of the picture.
Scene top_view(const Shapes& s, double volume) {
  Scene sc = side_view(s, volume, 0);
  sc.camera = {{0, 40, 14}, {0, 10, 0}, kFov};
  return sc;
}

TEST_F(Offscreen, LiquidFillsTheCupUpToTheRowOfItsLevel) {
  Shapes s;
  const double eye_y = 13;
  for (double volume : {150.0, 300.0, 450.0}) {
    const Image img = draw(side_view(s, volume, eye_y), kW, kH);
    write_png(::testing::TempDir() + "/probe_level_" + std::to_string(int(volume)) + ".png", img);
    const double level_y = 10 + s.cup.level({}, volume);  // -6 + V / (pi 16) above C
    const double bottom_y = 10 - 6;
    const int level_row = static_cast<int>(std::lround(testing::row_of_height(level_y, eye_y, kDist, kFov, kH)));
    const int bottom_row = static_cast<int>(std::lround(testing::row_of_height(bottom_y, eye_y, kDist, kFov, kH)));
    // Seen from above the surface, the cap shows as a band just above the level row: probe
    // the liquid from a few rows below the level to a few rows above the bottom...
    for (int row = level_row + 3; row < bottom_row - 3; ++row) {
      EXPECT_TRUE(testing::is_blue_liquid(img.at(kW / 2, row)))
          << "volume " << volume << ": row " << row << " should show liquid (level row "
          << level_row << ", bottom row " << bottom_row << ")";
    }
    // ...and nothing blue well above the level (the cap seen at this angle is thin).
    const int cap_rows = 10;
    for (int row = level_row - cap_rows - 12; row < level_row - cap_rows; ++row) {
      EXPECT_FALSE(testing::is_blue_liquid(img.at(kW / 2, row)))
          << "volume " << volume << ": row " << row << " is above the surface";
    }
  }
}

TEST_F(Offscreen, MoreLiquidReachesHigherRows) {
  Shapes s;
  auto top_blue_row = [&](double volume) {
    const Image img = draw(side_view(s, volume, 16), kW, kH);
    for (int row = 0; row < kH; ++row)
      if (testing::is_blue_liquid(img.at(kW / 2, row))) return row;
    return kH;
  };
  const int a = top_blue_row(100), b = top_blue_row(300), c = top_blue_row(500);
  EXPECT_LT(b, a);
  EXPECT_LT(c, b);
  EXPECT_EQ(top_blue_row(0), kH) << "an empty cup shows no liquid";
}

TEST_F(Offscreen, MarkLineSitsAtItsHeight) {
  Shapes s;
  const double mark = s.cup.level({}, 400);  // vessel frame
  const double eye_y = 10 + mark;             // look at the mark edge-on
  Scene sc = side_view(s, 0, eye_y);
  sc.marks.push_back({0, mark, "400 ml"});
  const Image img = draw(sc, kW, kH);
  write_png(::testing::TempDir() + "/probe_mark.png", img);
  const int row = static_cast<int>(std::lround(testing::row_of_height(10 + mark, eye_y, kDist, kFov, kH)));
  bool found = false;
  for (int r = row - 2; r <= row + 2; ++r) found = found || testing::is_mark_red(img.at(kW / 2, r));
  EXPECT_TRUE(found) << "no red mark near row " << row;
  for (int r : {row - 25, row + 25}) {
    EXPECT_FALSE(testing::is_mark_red(img.at(kW / 2, r))) << "red far from the mark, row " << r;
  }
  // The label is drawn to the right of the ring's rightmost point: dark red text on white.
  int label_pixels = 0;
  for (int x = kW / 2; x < kW; ++x)
    for (int r = row - 8; r <= row + 8; ++r) {
      const auto p = img.at(x, r);
      label_pixels += p[0] > 200 && p[1] > 200 && p[2] > 200;
    }
  EXPECT_GT(label_pixels, 50) << "no label panel beside the mark";
}

// The darkest darkening a stream of `droplets` droplets (a column at (0, y, 2.5), y from
// 10 to 40) makes on the left half of the picture, against the same scene without it. With
// the light along (-1, -2, 0) the shadow of the droplet at height y lands at x = -y / 2,
// z = 2.5 -- at y = 25, the 5 cm grid cell centre (-12.5, 2.5), clear of grid lines.
struct StreamShadow {
  double drop = 0;        // luminance lost at the darkest pixel (0..255)
  double floor_lum = 0;   // the bare floor's luminance there
  int x = -1, y = -1;     // where
  int pieces = 0;         // connected pieces of pixels darkened by 30 % or more
  int width = 0;          // columns the largest piece spans
};

StreamShadow stream_shadow(int droplets, const std::function<Image(const Scene&)>& draw) {
  Scene sc;
  sc.light_direction = {-1, -2, 0};
  sc.floor = {0, {0, 0}, 40};
  sc.camera = {{0, 30, 45}, {-6, 0, 0}, 45};
  for (int i = 0; i < droplets; ++i) {
    const float f = static_cast<float>(i);
    sc.particles.emplace_back(0.2f * std::cos(f * 2.4f), 10.0f + 30.0f * (f + 0.5f) / static_cast<float>(droplets),
                              2.5f + 0.2f * std::sin(f * 2.4f));
  }
  sc.particle_radius = droplet_radius(10);
  const Image with = draw(sc);
  Scene without = sc;
  without.particles.clear();
  const Image bare = draw(without);
  // Search the picture for the darkest drop (no restating of the renderer's projection).
  StreamShadow s;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW / 2; ++x) {
      const double drop = testing::luminance(bare.at(x, y)) - testing::luminance(with.at(x, y));
      if (drop > s.drop) s = {drop, testing::luminance(bare.at(x, y)), x, y};
    }
  // A streak, not a row of dots: flood-fill the clearly darkened pixels (4-neighbours).
  std::vector<int> seen(static_cast<std::size_t>(kW) * kH, 0);
  auto dark = [&](int x, int y) {
    const double b = testing::luminance(bare.at(x, y));
    return b - testing::luminance(with.at(x, y)) >= 0.3 * b;
  };
  for (int y0 = 0; y0 < kH; ++y0)
    for (int x0 = 0; x0 < kW / 2; ++x0) {
      if (seen[y0 * kW + x0] || !dark(x0, y0)) continue;
      ++s.pieces;
      int lo = x0, hi = x0;
      std::vector<std::pair<int, int>> todo{{x0, y0}};
      seen[y0 * kW + x0] = 1;
      while (!todo.empty()) {
        const auto [x, y] = todo.back();
        todo.pop_back();
        lo = std::min(lo, x);
        hi = std::max(hi, x);
        const std::pair<int, int> next[4] = {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}};
        for (const auto& [nx, ny] : next) {
          if (nx < 0 || nx >= kW / 2 || ny < 0 || ny >= kH || seen[ny * kW + nx] || !dark(nx, ny)) continue;
          seen[ny * kW + nx] = 1;
          todo.push_back({nx, ny});
        }
      }
      s.width = std::max(s.width, hi - lo + 1);
    }
  return s;
}

TEST_F(Offscreen, StreamShadowIsDarkerThanTheFloor) {
  // A dense stream (3000 droplets over 30 cm) and a sparse one like catch.lua's (45 in
  // flight): both must darken the floor by a margin a trainee sees at a glance -- at least
  // half the floor's luminance (the full shadow of a vessel darkens it by 60 %; before the
  // droplets' shadows were enlarged, 45 droplets darkened it by 31 %).
  for (int droplets : {3000, 45}) {
    const StreamShadow s = stream_shadow(droplets, [](const Scene& sc) { return draw(sc, kW, kH); });
    ASSERT_GE(s.x, 0) << droplets << " droplets changed nothing on the left half";
    EXPECT_GT(s.drop, 0.5 * s.floor_lum)
        << droplets << " droplets: the stream's shadow is too faint (" << s.drop << " of "
        << s.floor_lum << ")";
    // The darkening lies on the floor along the shadow line, left of the stream, not on the
    // stream itself (which is drawn near the centre column)...
    EXPECT_LT(s.x, kW / 2 - 20) << droplets << " droplets";
    // ...as one streak (the shadows of droplets at 10..40 cm land 15 cm along the floor),
    // not a dotted line a trainee must join up.
    EXPECT_EQ(s.pieces, 1) << droplets << " droplets";
    EXPECT_GT(s.width, 40) << droplets << " droplets: the streak spans only " << s.width << " columns";
  }
}

// The mark's line seen edge-on: its vertical profile at the centre column, as the fraction
// of the way from the bare wall (the same picture without the mark) to the line's core
// colour. An aliased line is a step (each pixel 0 or 1); the antialiased ribbon has a pixel
// of partial coverage on each side of its core.
TEST_F(Offscreen, MarkLineEdgesAreAntialiased) {
  Shapes s;
  const double mark = s.cup.level({}, 400);
  const double eye_y = 10 + mark + 3;  // a little above: the ring is a thin ellipse
  Scene sc = side_view(s, 0, eye_y);
  const Image bare = draw(sc, kW, kH);
  sc.marks.push_back({0, mark, ""});
  const Image with = draw(sc, kW, kH);
  const int x = kW / 2;
  int core = -1;
  double best = 0;
  for (int y = 0; y < kH; ++y) {
    const double d = std::abs(double(with.at(x, y)[1]) - bare.at(x, y)[1]);  // green drops most
    if (d > best) best = d, core = y;
  }
  ASSERT_GT(best, 30) << "no mark line in the centre column";
  auto fraction = [&](int y) {
    double num = 0, den = 0;
    for (int c = 0; c < 3; ++c) {
      const double b = bare.at(x, y)[c], m = with.at(x, core)[c], p = with.at(x, y)[c];
      num += (p - b) * (m - b);
      den += (m - b) * (m - b);
    }
    return num / den;
  };
  for (int dir : {-1, 1}) {
    bool partial = false;
    for (int k = 1; k <= 6; ++k) {
      const double f = fraction(core + dir * k);
      partial = partial || (f > 0.12 && f < 0.88);
    }
    EXPECT_TRUE(partial) << "no partly covered pixel on the " << (dir < 0 ? "upper" : "lower")
                         << " edge of the mark line (row " << core << ")";
  }
}

TEST_F(Offscreen, MultisamplingChangesOnlyTheEdges) {
  Shapes s;
  const Scene sc = testing::catch_scene(s, 500);
  const Image plain = draw(sc, 320, 180);
  renderer_->set_samples(4);
  const int samples = renderer_->samples();
  const Image smooth = draw(sc, 320, 180);
  renderer_->set_samples(1);
  EXPECT_EQ(renderer_->samples(), 1);
  ASSERT_GT(samples, 1) << "this GL offers no multisampling";
  const auto d = testing::compare(plain, smooth, 8);
  EXPECT_GT(d.fraction_over, 0.002) << "multisampling changed nothing";
  EXPECT_LT(d.fraction_over, 0.15) << "multisampling changed more than edges";
  EXPECT_LT(d.mean_abs, 3.0);
  EXPECT_EQ(draw(sc, 320, 180).rgba, plain.rgba) << "switching it off restores the plain frame";
}

TEST_F(Offscreen, MixBlendsKindColoursByProportion) {
  Shapes s;
  Scene sc = top_view(s, 400);
  sc.kind_colours = {{0.25f, 0.5f, 0.95f}, {0.95f, 0.55f, 0.15f}};
  auto ratio = [&](std::vector<double> mix) {
    sc.vessels[0].mix = std::move(mix);
    const Image img = draw(sc, kW, kH);
    write_png(::testing::TempDir() + "/probe_mix.png", img);
    const auto px = img.at(kW / 2, kH / 2 + 10);
    return (px[0] + 1.0) / (px[2] + 1.0);  // red over blue
  };
  const double blue = ratio({1, 0}), orange = ratio({0, 1}), half = ratio({1, 1});
  EXPECT_LT(blue, 0.5);
  EXPECT_GT(orange, 3.0);
  EXPECT_GT(half, blue * 1.5);
  EXPECT_LT(half, orange / 1.5);
}

TEST_F(Offscreen, DippedVesselIsCutOutOfTheSurface) {
  Shapes s;
  Scene sc;
  VesselDraw basin;
  basin.shape = &s.basin;
  basin.pose.position = {0, 4.4, 0};
  basin.volume = 2000;
  basin.level = s.basin.level({}, 2000);
  sc.vessels.push_back(basin);
  VesselDraw ladle;
  ladle.shape = &s.ladle;
  ladle.pose.position = {0, 4.4 + basin.level + 1.0, 0};
  sc.vessels.push_back(ladle);
  sc.camera = {{0, 45, 1}, {0, 0, 0}, 40};  // straight down
  const Image plain = draw(sc, kW, kH);
  sc.vessels[0].dipped = {1};
  const Image cut = draw(sc, kW, kH);
  // Inside the ladle's footprint the surface is gone; away from it nothing changed.
  EXPECT_GT(std::abs(testing::luminance(plain.at(kW / 2, kH / 2)) - testing::luminance(cut.at(kW / 2, kH / 2))), 15);
  EXPECT_EQ(plain.at(kW / 2 + 80, kH / 2), cut.at(kW / 2 + 80, kH / 2));
}

TEST_F(Offscreen, SubmergedVesselSurfaceIsNotDrawn) {
  Shapes s;
  Scene sc = top_view(s, 400);
  const Image shown = draw(sc, kW, kH);
  sc.vessels[0].submerged = true;
  const Image hidden = draw(sc, kW, kH);
  EXPECT_NE(shown.at(kW / 2, kH / 2 + 10), hidden.at(kW / 2, kH / 2 + 10));
}

TEST_F(Offscreen, SameSceneSamePixels) {
  Shapes s;
  const Scene sc = testing::catch_scene(s, 500);
  const Image a = draw(sc, 320, 180), b = draw(sc, 320, 180);
  EXPECT_EQ(a.rgba, b.rgba);
}

TEST(MeshBuild, ClippedCylinderHoldsItsLevel) {
  testing::MeshCylinder cyl(4, 12, 0, 64);
  geometry::Pose pose;
  pose.position = {1, 10, -2};
  Triangles body, cap;
  add_clipped_below(cyl.cavity_mesh(), pose, 10.0, body, cap);
  ASSERT_FALSE(body.empty());
  ASSERT_FALSE(cap.empty());
  for (const auto& v : body) EXPECT_LE(v.py, 10.0f + 1e-4f);
  double area = 0;
  for (std::size_t i = 0; i < cap.size(); i += 3) {
    EXPECT_FLOAT_EQ(cap[i].py, 10.0f);
    EXPECT_GT(cap[i].ny, 0.99f);  // the surface faces up
    const Eigen::Vector2d a(cap[i].px, cap[i].pz), b(cap[i + 1].px, cap[i + 1].pz),
        c(cap[i + 2].px, cap[i + 2].pz);
    area += 0.5 * std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
  }
  // A 64-gon inscribed in r = 4 loses 2 pi^2 / (3 n^2) of the circle's area.
  const double expected = std::numbers::pi * 16 * (1 - 2 * std::numbers::pi * std::numbers::pi / (3.0 * 64 * 64));
  EXPECT_NEAR(area, expected, 0.01 * expected);
}

TEST(MeshBuild, LevelBelowTheCavityGivesNothing) {
  testing::MeshCylinder cyl(4, 12, 0);
  Triangles body, cap;
  add_clipped_below(cyl.cavity_mesh(), geometry::Pose{}, -7.0, body, cap);
  EXPECT_TRUE(body.empty());
  EXPECT_TRUE(cap.empty());
}

TEST(MeshBuild, SliceOfTiltedCylinderIsARingAtTheMarkHeight) {
  testing::MeshCylinder cyl(4, 12, 0, 32);
  geometry::Pose pose;
  pose.orientation.theta = 0.3;
  const auto segs = slice_vessel(cyl.cavity_mesh(), pose, 2.0);
  EXPECT_EQ(segs.size(), 64u);  // two side triangles per segment, one crossing each
  const geometry::Mat3 r = geometry::rotation(pose.orientation);
  for (const auto& s : segs)
    for (const auto& p : s) EXPECT_NEAR((r.transpose() * p).y(), 2.0, 1e-9);
}

TEST(BubbleLevel, CentredWhenLevelAndTowardsTheHighSide) {
  EXPECT_NEAR(bubble_offset({}).norm(), 0.0, 1e-12);
  // theta > 0 leans the up axis towards -x: the rim's +x side rises; the bubble goes right.
  const auto b = bubble_offset({0.1, 0, 0});
  EXPECT_GT(b.x(), 0.3);
  EXPECT_NEAR(b.y(), 0.0, 1e-9);
  EXPECT_NEAR(bubble_offset({1.0, 0, 0}).norm(), 1.0, 1e-9) << "clamped to the rim";
}

TEST(Droplet, RadiusOfOneNthOfACc) {
  const double r = droplet_radius(10);
  EXPECT_NEAR(4.0 / 3.0 * std::numbers::pi * r * r * r, 0.1, 1e-12);
  EXPECT_EQ(droplet_radius(0), 0);
}

TEST(Png, RoundTripsAndNamesAnUnreadableFile) {
  Image img;
  img.width = 3;
  img.height = 2;
  img.rgba = {1, 2, 3, 255, 4, 5, 6, 255, 7, 8, 9, 255, 10, 11, 12, 255, 13, 14, 15, 255, 16, 17, 18, 255};
  const std::string path = ::testing::TempDir() + "/roundtrip.png";
  write_png(path, img);
  EXPECT_EQ(read_png(path).rgba, img.rgba);
  try {
    read_png("/nonexistent/x.png");
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.png"), std::string::npos);
  }
  EXPECT_THROW(write_png("/nonexistent/dir/x.png", img), RenderError);
}

}  // namespace
}  // namespace pourlab::render
