// The CPU half of a frame (engine/render/frame_geometry.hpp), checked without GL: the
// shadows' rectangle holds every caster's shadow, the draws match the scene, the floor cells
// tile the floor square, the camera's matrices, the one light, and the kinds' colour table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render/frame_geometry.hpp"
#include "test_scenes.hpp"

namespace pourlab::render {
namespace {

using testing::Shapes;

constexpr int kW = 640, kH = 360;

bool inside(const FloorRect& r, const Eigen::Vector2f& q) {
  return q.x() >= r.x0 && q.x() <= r.x1 && q.y() >= r.z0 && q.y() <= r.z1;
}
bool on_floor_square(const Scene& sc, const Eigen::Vector2f& q) {
  const double h = sc.floor.half_size;
  return std::abs(q.x() - sc.floor.centre.x()) <= h && std::abs(q.y() - sc.floor.centre.y()) <= h;
}

// Every caster point (vessel walls, taps, particles) whose shadow falls on the floor square
// has it inside the shadows' rectangle; returns how many were checked.
int expect_shadows_inside(const Scene& sc, const FrameGeometry& f) {
  int checked = 0;
  auto check = [&](const Eigen::Vector3f& p, const char* what) {
    if (p.y() < sc.floor.y) return;
    const Eigen::Vector2f q = shadow_on_floor(p, f.shadow.light, f.shadow.floor_y);
    if (!on_floor_square(sc, q)) return;
    ++checked;
    EXPECT_TRUE(inside(f.shadow.rect, q)) << what << " at (" << p.transpose() << ") casts onto ("
                                          << q.transpose() << "), outside the shadows' rectangle";
  };
  for (const auto& v : f.vessels)
    for (int k = v.wall.first; k < v.wall.first + v.wall.count; ++k) {
      const Vertex& t = f.triangles[k];
      check({t.px, t.py, t.pz}, "a vessel wall");
    }
  for (int k = f.taps.first; k < f.taps.first + f.taps.count; ++k) {
    const Vertex& t = f.triangles[k];
    check({t.px, t.py, t.pz}, "a tap");
  }
  for (const auto& p : sc.particles) check(p, "a particle");
  return checked;
}

TEST(FrameGeometry, ShadowRectangleHoldsEveryCastersShadow) {
  Shapes s;
  const Scene sc = testing::catch_scene(s, 2000);
  const FrameGeometry f = frame_geometry(sc, kW, kH);
  ASSERT_FALSE(f.shadow.rect.empty());
  EXPECT_GT(expect_shadows_inside(sc, f), 2000);
  // Within the floor square, and the same rectangle in mask texels.
  const ShadowGeometry& g = f.shadow;
  EXPECT_GE(g.rect.x0, sc.floor.centre.x() - sc.floor.half_size - 1e-4);
  EXPECT_LE(g.rect.x1, sc.floor.centre.x() + sc.floor.half_size + 1e-4);
  EXPECT_GE(g.x0, 0);
  EXPECT_LE(g.x1, kShadowMaskTexels);
  EXPECT_LT(g.x0, g.x1);
  EXPECT_LT(g.z0, g.z1);
  EXPECT_NEAR(g.rect.x0, sc.floor.centre.x() - sc.floor.half_size + static_cast<float>(g.x0) * g.texel_cm, 1e-4);
  EXPECT_NEAR(g.rect.z1, sc.floor.centre.y() - sc.floor.half_size + static_cast<float>(g.z1) * g.texel_cm, 1e-4);
}

TEST(FrameGeometry, ShadowRectangleFollowsACasterMovedAway) {
  Shapes s;
  Scene sc = testing::catch_scene(s, 300);
  const FloorRect before = frame_geometry(sc, kW, kH).shadow.rect;
  sc.vessels[1].pose.position.x() -= 40;  // the basin, to the far left of the floor
  const FrameGeometry f = frame_geometry(sc, kW, kH);
  EXPECT_LT(f.shadow.rect.x0, before.x0 - 10);
  EXPECT_FLOAT_EQ(f.shadow.rect.x0, static_cast<float>(sc.floor.centre.x() - sc.floor.half_size)) << "cut at the floor's edge";
  EXPECT_GT(expect_shadows_inside(sc, f), 300);
}

TEST(FrameGeometry, NoCasterAboveTheFloorMeansNoShadowAndABareFloor) {
  Shapes s;
  Scene sc = testing::catch_scene(s, 0);
  sc.taps.clear();
  sc.floor.y = 100;  // everything below the floor
  const FrameGeometry f = frame_geometry(sc, kW, kH);
  EXPECT_TRUE(f.shadow.rect.empty());
  EXPECT_EQ(f.floor_shaded.count, 0);
  EXPECT_EQ(f.floor_bare.count, 6 * 4);  // the four quadrants around an empty middle
}

// Area of the triangles of a range, seen from above.
double area_xz(const FrameGeometry& f, Range r) {
  double a = 0;
  for (int k = r.first; k + 2 < r.first + r.count; k += 3) {
    const Vertex &p = f.triangles[k], &q = f.triangles[k + 1], &t = f.triangles[k + 2];
    a += 0.5 * std::abs((q.px - p.px) * (t.pz - p.pz) - (t.px - p.px) * (q.pz - p.pz));
  }
  return a;
}

TEST(FrameGeometry, FloorCellsTileTheFloorSquare) {
  Shapes s;
  const Scene sc = testing::catch_scene(s, 2000);
  const FrameGeometry f = frame_geometry(sc, kW, kH);
  const double side = 2 * sc.floor.half_size;
  EXPECT_NEAR(area_xz(f, f.floor_shaded) + area_xz(f, f.floor_bare), side * side, 1e-2);
  const FloorRect& r = f.shadow.rect;
  EXPECT_NEAR(area_xz(f, f.floor_shaded), (r.x1 - r.x0) * (r.z1 - r.z0), 1e-2);
  for (int k = f.floor_shaded.first; k < f.floor_shaded.first + f.floor_shaded.count; ++k)
    EXPECT_FLOAT_EQ(f.triangles[k].py, static_cast<float>(sc.floor.y));
}

float min_y(const FrameGeometry& f, Range r) {
  float y = 1e30f;
  for (int k = r.first; k < r.first + r.count; ++k) y = std::min(y, f.triangles[k].py);
  return y;
}

TEST(SetGeometry, NoSetDrawsNoPartAndKeepsThePosts) {
  Shapes s;
  const Scene sc = testing::catch_scene(s, 2000);
  const FrameGeometry f = frame_geometry(sc, kW, kH);
  EXPECT_EQ(f.set, SetKind::none);
  for (const Range& r : f.set_parts) EXPECT_EQ(r.count, 0);
  EXPECT_EQ(f.taps.count, 36);  // one square post: 4 sides and 2 caps of 2 triangles
  EXPECT_GT(min_y(f, f.taps), 30.0f);  // it hangs from nowhere above the floor
}

TEST(SetGeometry, EveryPartIsDrawnAndTheTapStandsOnTheCounter) {
  Shapes s;
  for (SetKind kind : {SetKind::lab, SetKind::kitchen}) {
    const Scene sc = testing::set_scene(s, kind);
    const FrameGeometry f = frame_geometry(sc, kW, kH);
    EXPECT_EQ(f.set, kind);
    for (std::size_t k = 0; k < f.set_parts.size(); ++k) EXPECT_GT(f.set_parts[k].count, 0) << "part " << k;
    // The tap's body reaches down to the counter top (its riser's base) and its nozzle still
    // ends at the mouth the stream leaves from.
    EXPECT_FLOAT_EQ(min_y(f, f.taps), static_cast<float>(sc.floor.y));
    bool mouth = false;
    for (int k = f.taps.first; k < f.taps.first + f.taps.count; ++k)
      mouth = mouth || std::abs(f.triangles[k].py - 40.0f) < 1e-4f;
    EXPECT_TRUE(mouth);
    EXPECT_EQ(f.sink, (std::array<float, 4>{-10, -9, 10, 9}));
    // The shadows' rectangle still holds every caster's shadow, the taps' bodies included.
    EXPECT_GT(expect_shadows_inside(sc, f), 0);
  }
}

TEST(SetGeometry, CounterTopReachesTheEndsAndStopsAtTheFrontEdge) {
  Shapes s;
  const Scene sc = testing::set_scene(s, SetKind::lab);
  const FrameGeometry f = frame_geometry(sc, kW, kH);
  float x0 = 1e30f, x1 = -1e30f, z0 = 1e30f, z1 = -1e30f;
  for (Range r : {f.floor_shaded, f.floor_bare})
    for (int k = r.first; k < r.first + r.count; ++k) {
      x0 = std::min(x0, f.triangles[k].px);
      x1 = std::max(x1, f.triangles[k].px);
      z0 = std::min(z0, f.triangles[k].pz);
      z1 = std::max(z1, f.triangles[k].pz);
    }
  EXPECT_FLOAT_EQ(x0, static_cast<float>(sc.set.x0));
  EXPECT_FLOAT_EQ(x1, static_cast<float>(sc.set.x1));
  // The floor square reaches z = -4 - 45 behind the splashback, which hides it; in front it
  // would reach 41 but stops at the edge, where the cabinets hang.
  EXPECT_FLOAT_EQ(z0, static_cast<float>(sc.floor.centre.y() - sc.floor.half_size));
  EXPECT_FLOAT_EQ(z1, static_cast<float>(sc.set.front_z));
  const double width = sc.set.x1 - sc.set.x0, depth = sc.set.front_z - z0;
  EXPECT_NEAR(area_xz(f, f.floor_shaded) + area_xz(f, f.floor_bare), width * depth, 1e-1);
}

// Printed graduations: ticks only on the vessel's front (its own +z side, so they turn with
// it), at their heights, numbers only beside the labelled ones.
TEST(Graduations, TicksOnTheVesselsFrontAtTheirHeightsTurningWithIt) {
  Shapes s;
  for (double psi : {0.0, 1.2}) {
    Scene sc = testing::catch_scene(s, 0);
    sc.vessels[0].pose.orientation = {0.0, 0.0, psi};
    const double h[3] = {s.cup.level({}, 100), s.cup.level({}, 200), s.cup.level({}, 300)};
    sc.graduations.push_back({0, {h[0], h[1], h[2]}, {"", "200", ""}});
    const FrameGeometry f = frame_geometry(sc, kW, kH);
    ASSERT_GT(f.graduations.count, 0);
    const auto& pose = sc.vessels[0].pose;
    const geometry::Mat3 r = geometry::rotation(pose.orientation);
    int at[3] = {0, 0, 0};
    for (int k = f.graduations.first; k < f.graduations.first + f.graduations.count; ++k) {
      const auto& t = f.triangles[k];
      const Eigen::Vector3d m = r.transpose() * (Eigen::Vector3d(t.px, t.py, t.pz) - pose.position);
      EXPECT_GT(m.z(), 0.0) << "a tick behind the vessel at psi " << psi;
      for (int i = 0; i < 3; ++i) at[i] += std::abs(m.y() - h[i]) < 0.5 ? 1 : 0;
    }
    EXPECT_GT(at[0], 0);
    EXPECT_GT(at[2], 0);
    EXPECT_GT(at[1], at[0]) << "the labelled tick is longer";
    int printed = 0;
    for (const auto& l : f.labels) printed += l.printed ? 1 : 0;
    EXPECT_EQ(printed, 1);
  }
}

// A tick where a mark's ring runs is left out (its number is not): the two ribbons on the
// same wall at the same depth fought, speckles across the ring.
TEST(Graduations, NoTickUnderAMarksRingButItsNumber) {
  Shapes s;
  Scene sc = testing::catch_scene(s, 0);
  sc.marks.clear();
  const double h[3] = {s.cup.level({}, 100), s.cup.level({}, 200), s.cup.level({}, 300)};
  sc.graduations.push_back({0, {h[0], h[1], h[2]}, {"", "200", ""}});
  sc.marks.push_back({0, h[1], "200 cc"});
  const FrameGeometry f = frame_geometry(sc, kW, kH);
  const auto& pose = sc.vessels[0].pose;
  int at[3] = {0, 0, 0};
  for (int k = f.graduations.first; k < f.graduations.first + f.graduations.count; ++k) {
    const auto& t = f.triangles[k];
    for (int i = 0; i < 3; ++i) at[i] += std::abs(t.py - pose.position.y() - h[i]) < 0.5 ? 1 : 0;
  }
  EXPECT_GT(at[0], 0);
  EXPECT_EQ(at[1], 0) << "a tick under the mark's ring";
  EXPECT_GT(at[2], 0);
  EXPECT_GT(f.marks.count, 0);
  int printed = 0;
  for (const auto& l : f.labels) printed += l.printed ? 1 : 0;
  EXPECT_EQ(printed, 1) << "the tick's number stays";
}

TEST(FrameGeometry, DrawsMatchTheScene) {
  Shapes s;
  Scene sc = testing::catch_scene(s, 2000);
  sc.vessels.push_back(sc.vessels[0]);  // a fourth vessel: an empty cup
  sc.vessels.back().volume = 0;
  sc.vessels.back().pose.position.x() = -15;
  sc.vessels.push_back(sc.vessels[0]);  // and a fifth: submerged, surface not drawn
  sc.vessels.back().submerged = true;
  sc.vessels.back().pose.position.x() = -25;
  const FrameGeometry f = frame_geometry(sc, kW, kH);
  ASSERT_EQ(f.vessels.size(), sc.vessels.size());
  for (std::size_t i = 0; i < sc.vessels.size(); ++i) {
    const auto& shape = *sc.vessels[i].shape;
    EXPECT_EQ(f.vessels[i].wall.count, static_cast<int>(3 * shape.outer_mesh().triangles.size())) << i;
    EXPECT_EQ(f.vessels[i].rim.count, static_cast<int>(6 * shape.rim().size())) << i;  // a ribbon per rim edge
    EXPECT_EQ(f.vessels[i].held, sc.vessels[i].held) << i;
  }
  EXPECT_GT(f.vessels[0].body.count, 0);
  EXPECT_GT(f.vessels[0].cap.count, 0);
  EXPECT_EQ(f.vessels[0].cut.count, 0) << "nothing is dipped into the cup";
  EXPECT_GT(f.vessels[1].cut.count, 0) << "the ladle is dipped into the basin";
  EXPECT_EQ(f.vessels[3].body.count + f.vessels[3].cap.count, 0) << "an empty cup has no liquid";
  EXPECT_GT(f.vessels[4].body.count, 0);
  EXPECT_EQ(f.vessels[4].cap.count, 0) << "a submerged vessel's surface is not drawn";
  EXPECT_EQ(f.taps.count, 3 * 2 * 6) << "a tap is a square tube: four sides and two ends of two triangles";
  EXPECT_GT(f.marks.count, 0);
  ASSERT_EQ(f.labels.size(), 1u);
  EXPECT_EQ(f.labels[0].text, "400 ml");
  EXPECT_EQ(f.particle_count, 2000);
  EXPECT_EQ(f.particles.size(), 4u * 2000);
  // The ranges lie in the buffer one after another, none overlapping.
  std::vector<Range> ranges{f.taps, f.marks, f.floor_shaded, f.floor_bare};
  for (const auto& v : f.vessels) ranges.insert(ranges.end(), {v.wall, v.rim, v.body, v.cap, v.cut});
  std::sort(ranges.begin(), ranges.end(), [](Range a, Range b) { return a.first < b.first; });
  int end = 0, total = 0;
  for (const Range r : ranges) {
    if (r.count == 0) continue;
    EXPECT_GE(r.first, end);
    end = r.first + r.count;
    total += r.count;
  }
  EXPECT_EQ(total, static_cast<int>(f.triangles.size()));
}

TEST(FrameGeometry, AtMostSoManyDropletsGoIntoTheShadowMask) {
  Shapes s;
  for (int n : {0, 1, 2000, 2001, 10000, 100000}) {
    const FrameGeometry f = frame_geometry(testing::catch_scene(s, n), 320, 180);
    const ShadowGeometry& g = f.shadow;
    EXPECT_LE(g.droplets, kMaskDroplets) << n;
    EXPECT_GE(g.droplet_stride, 1) << n;
    // Every k-th of them, and together they reach the last one.
    EXPECT_EQ(g.droplets, n == 0 ? 0 : (n + g.droplet_stride - 1) / g.droplet_stride) << n;
    if (n > 0) {
      EXPECT_LE((g.droplets - 1) * g.droplet_stride, n - 1) << n;
    }
    if (n <= kMaskDroplets) {
      EXPECT_EQ(g.droplet_stride, 1) << "a sparse stream is drawn whole: " << n;
    }
    EXPECT_GE(g.droplet_texels, kDropShadowTexels);
  }
}

TEST(FrameGeometry, CameraTargetIsTheCentreOfThePicture) {
  Shapes s;
  const Scene sc = testing::catch_scene(s, 10);
  const FrameGeometry f = frame_geometry(sc, kW, kH);
  const Eigen::Vector3f t = sc.camera.target.cast<float>();
  const Eigen::Vector4f c = f.view_projection * Eigen::Vector4f(t.x(), t.y(), t.z(), 1);
  EXPECT_NEAR(c.x() / c.w(), 0, 1e-5);
  EXPECT_NEAR(c.y() / c.w(), 0, 1e-5);
  EXPECT_GT(c.w(), 0);
  EXPECT_EQ(f.eye, sc.camera.eye.cast<float>());
  // A point above the target shows higher up; one to the camera's right, to the right.
  const Eigen::Vector4f up = f.view_projection * Eigen::Vector4f(t.x(), t.y() + 5, t.z(), 1);
  EXPECT_GT(up.y() / up.w(), 0.05);
  // The particles' sprite radius: r * P11 * h / 2 with P11 = 1 / tan(fov / 2).
  const double p11 = 1 / std::tan(sc.camera.fov_y_deg * std::numbers::pi / 360);
  EXPECT_NEAR(f.particle_radius_px, sc.particle_radius * p11 * kH / 2, 1e-3);
}

TEST(FrameGeometry, TheNextTapsCueSitsAtItsMouthOnTheScreen) {
  Shapes s;
  Scene sc = testing::catch_scene(s, 0);
  ASSERT_FALSE(sc.taps.empty());
  const FrameGeometry plain = frame_geometry(sc, kW, kH);
  for (const auto& l : plain.labels) EXPECT_FALSE(l.cue) << "no cue unless asked";
  sc.tap_cue = {0, "next in 1.0 s", 0.25};
  const FrameGeometry f = frame_geometry(sc, kW, kH);
  ASSERT_EQ(f.labels.size(), plain.labels.size() + 1);
  const ScreenLabel& cue = f.labels.back();
  EXPECT_TRUE(cue.cue);
  EXPECT_EQ(cue.text, "next in 1.0 s");
  EXPECT_FLOAT_EQ(cue.phase, 0.25f);
  const Eigen::Vector3d& p = sc.taps[0].position;
  const Eigen::Vector4f c = f.view_projection * Eigen::Vector4f(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                                                static_cast<float>(p.z()), 1);
  EXPECT_NEAR(cue.x, (c.x() / c.w() * 0.5f + 0.5f) * kW, 0.01);
  EXPECT_NEAR(cue.y, (0.5f - c.y() / c.w() * 0.5f) * kH, 0.01);
  sc.tap_cue.tap = static_cast<int>(sc.taps.size());  // no such tap: no cue, no crash
  EXPECT_EQ(frame_geometry(sc, kW, kH).labels.size(), plain.labels.size());
}

TEST(FrameGeometry, MarkLabelSitsAtTheRingsRightmostPoint) {
  Shapes s;
  const Scene sc = testing::catch_scene(s, 0);
  const FrameGeometry f = frame_geometry(sc, kW, kH);
  ASSERT_EQ(f.labels.size(), 1u);
  float rightmost = -1e30f;
  for (int k = f.marks.first; k < f.marks.first + f.marks.count; ++k) {
    const Vertex& v = f.triangles[k];
    const Eigen::Vector4f c = f.view_projection * Eigen::Vector4f(v.px, v.py, v.pz, 1);
    rightmost = std::max(rightmost, (c.x() / c.w() * 0.5f + 0.5f) * kW);
  }
  // The ribbons reach a tube's radius and a pixel beyond the ring itself.
  EXPECT_NEAR(f.labels[0].x, rightmost, 6.0);
}

TEST(FrameGeometry, OneLightAndItsDefault) {
  Shapes s;
  Scene sc = testing::catch_scene(s, 10);
  EXPECT_EQ(sc.light_direction, default_light_direction()) << "a scene starts with the default light";
  const Eigen::Vector3f unit = default_light_direction().cast<float>().normalized();
  EXPECT_TRUE(frame_geometry(sc, kW, kH).shadow.light.isApprox(unit));
  sc.light_direction = {-1, -2, 0};
  EXPECT_TRUE(frame_geometry(sc, kW, kH).shadow.light.isApprox(Eigen::Vector3f(-1, -2, 0).normalized()));
  // A light that does not point down casts no shadow on the floor: the default instead.
  for (const Eigen::Vector3d& bad : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0),
                                    Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, std::nan(""), 0)}) {
    sc.light_direction = bad;
    EXPECT_TRUE(frame_geometry(sc, kW, kH).shadow.light.isApprox(unit)) << bad.transpose();
  }
}

TEST(FrameGeometry, EveryKindTheWorldAllowsHasItsOwnColour) {
  Shapes s;
  Scene sc = testing::catch_scene(s, 300);
  sc.kind_colours.clear();
  for (int k = 0; k < 255; ++k) sc.kind_colours.push_back({static_cast<float>(k) / 255.0f, 1 - static_cast<float>(k) / 255.0f, 0.5f});
  for (std::size_t i = 0; i < sc.kinds.size(); ++i) sc.kinds[i] = static_cast<std::uint8_t>(i % 255);
  const FrameGeometry f = frame_geometry(sc, kW, kH);
  ASSERT_EQ(f.kind_table.size(), 3u * kKindTableSize);
  for (int k = 0; k < 255; ++k) {
    EXPECT_EQ(f.kind_table[3 * k], sc.kind_colours[k].r) << k;
    EXPECT_EQ(f.kind_table[3 * k + 1], sc.kind_colours[k].g) << k;
  }
  EXPECT_EQ(f.kind_table[3 * 255], kUnknownKindColour.r) << "a kind without a colour is grey";
  for (int i = 0; i < f.particle_count; ++i) EXPECT_EQ(f.particles[4 * i + 3], static_cast<float>(i % 255));
}

TEST(FrameGeometry, LiquidColourBlendsTheMixByProportion) {
  Shapes s;
  Scene sc = testing::catch_scene(s, 0);  // kinds blue (0.25, 0.5, 0.95) and orange (0.95, 0.55, 0.15)
  const FrameGeometry f = frame_geometry(sc, kW, kH);
  // The basin holds half and half; its body is lit at 0.9 of the mix.
  EXPECT_NEAR(f.vessels[1].body_colour.r, 0.9 * 0.6, 1e-6);
  EXPECT_NEAR(f.vessels[1].body_colour.g, 0.9 * 0.525, 1e-6);
  EXPECT_NEAR(f.vessels[1].body_colour.b, 0.9 * 0.55, 1e-6);
  EXPECT_NEAR(f.vessels[0].body_colour.b, 0.9 * 0.95, 1e-6) << "the cup holds the first kind";
  VesselDraw none;
  EXPECT_EQ(liquid_colour(none, {}).b, kDefaultLiquidColour.b);
}

TEST(FrameGeometry, ReusedStorageGivesTheSameFrame) {
  Shapes s;
  FrameGeometry f;
  build_frame_geometry(testing::catch_scene(s, 5000), kW, kH, f);
  build_frame_geometry(testing::catch_scene(s, 100), 320, 180, f);
  const FrameGeometry fresh = frame_geometry(testing::catch_scene(s, 100), 320, 180);
  ASSERT_EQ(f.triangles.size(), fresh.triangles.size());
  EXPECT_EQ(f.particles, fresh.particles);
  EXPECT_EQ(f.labels.size(), fresh.labels.size());
  EXPECT_EQ(f.shadow.x0, fresh.shadow.x0);
  EXPECT_EQ(f.shadow.droplets, fresh.shadow.droplets);
  EXPECT_THROW(build_frame_geometry(testing::catch_scene(s, 1), 0, 10, f), RenderError);
}

}  // namespace
}  // namespace pourlab::render

namespace pourlab::render {
namespace {

TEST(FrameGeometry, AFlowingBodyIsItsWetCellsSurfaceAndEdgesAndNothingWithoutOne) {
  Shapes s;
  Scene sc = testing::catch_scene(s, 100);
  const FrameGeometry before = frame_geometry(sc, kW, kH);
  EXPECT_TRUE(before.bodies.empty());
  // A 4 x 3 grid of 1 cm cells, level at y = 2 where wet, one corner cell dry.
  BodyDraw b;
  b.nx = 4;
  b.nz = 3;
  b.origin = Eigen::Vector3d(-2, 0, -1.5);
  b.surface.assign(12, 2.0);
  b.surface[0] = std::nan("");
  b.mix = {1.0};
  sc.bodies.push_back(b);
  const FrameGeometry f = frame_geometry(sc, kW, kH);
  ASSERT_EQ(f.bodies.size(), 1u);
  const Range r = f.bodies[0].surface;
  // 11 wet cells of two triangles, and the sides of the wet cells on the grid's edge:
  // 9 cells there, 2 of them corners with two faces, less the dry corner's two.
  const int edge_faces = 4 + 4 + 3 + 3 - 2;
  EXPECT_EQ(r.count, 6 * 11 + 6 * edge_faces);
  int up = 0;
  for (int k = r.first; k < r.first + r.count; ++k) {
    const Vertex& v = f.triangles[static_cast<std::size_t>(k)];
    ASSERT_TRUE(std::isfinite(v.px) && std::isfinite(v.py) && std::isfinite(v.nx));
    EXPECT_GE(v.px, -2.0f);
    EXPECT_LE(v.px, 2.0f);
    if (v.ny > 0.99f) {
      ++up;
      EXPECT_FLOAT_EQ(v.py, 2.0f);  // a level surface: every corner at the level
    }
  }
  EXPECT_EQ(up, 6 * 11);
  // The body only adds its own range.
  EXPECT_EQ(f.triangles.size(), before.triangles.size() + static_cast<std::size_t>(r.count));
}

}  // namespace
}  // namespace pourlab::render
