// Vessels from OBJ meshes: convex cups, composites, and clear errors for broken meshes.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "closed_forms.hpp"
#include "shape_checks.hpp"

using namespace pourlab::geometry;
using namespace pourlab::geometry::testing;

namespace {
const std::string kData = POURLAB_GEOMETRY_DATA;
const std::string kMeshes = POURLAB_MESHES;
}  // namespace

TEST(ObjMesh, OpenBoxIsTheBoxShape) {
  const auto m = parse_shape(kData + "/open_box.obj");
  const auto b = parse_shape("box:w=1,h=1,d=1");
  EXPECT_NEAR(m->radius(), b->radius(), 1e-12);
  for (const Orientation o : {Orientation{}, Orientation{0.3, 0.2, 0.1}, Orientation{-0.5, 0.7, 2.0}}) {
    EXPECT_NEAR(m->capacity(o), b->capacity(o), 1e-12) << o.theta;
    EXPECT_TRUE(m->pour_point(o).isApprox(b->pour_point(o), 1e-12) ||
                std::abs(m->pour_point(o).y() - b->pour_point(o).y()) < 1e-12);
    EXPECT_NEAR(m->level(o, 0.3), b->level(o, 0.3), 1e-12);
    EXPECT_NEAR(m->lip_width(o, 0.05), b->lip_width(o, 0.05), 1e-12);
  }
  EXPECT_EQ(m->rim().size(), 4u);
}

TEST(ObjMesh, SixtyFourFaceCupApproachesItsFrustum) {
  const auto m = parse_shape(kMeshes + "/cup64.obj");
  // A 63-gon inscribed in a circle holds (n / 2pi) sin(2pi / n) of its area (docs/model.md 5).
  const double k = 63 / (2 * kPi) * std::sin(2 * kPi / 63);
  const double frustum = kPi * 10 * (9 + 12 + 16) / 3;
  EXPECT_NEAR(m->capacity({}), k * frustum, 1e-9 * frustum);
  EXPECT_NEAR(m->lowest({}), -5, 1e-12);
  const auto f = parse_shape("frustum:r0=3,r1=4,h=10");
  for (const Orientation o : {Orientation{0.2, 0.3, 0}, Orientation{0.6, -0.4, 1}}) {
    EXPECT_NEAR(m->capacity(o), f->capacity(o), 0.01 * frustum);
    const double v = 0.5 * m->capacity(o);
    EXPECT_NEAR(m->volume(o, m->level(o, v)), v, 1e-9 * frustum);
  }
}

TEST(ObjMesh, FlaskIsACompositeOfBulbAndNeck) {
  const auto m = parse_shape(kMeshes + "/flask.obj");
  // Upright: full to the neck's rim; the neck (24-gon prism) holds its own share.
  const double neck = 24 * 0.5 * 1.5 * 1.5 * std::sin(2 * kPi / 24) * 6;
  const double full = m->capacity({});
  const double at_shoulder = m->volume({}, m->lowest({}) + 8);  // bulb from -5 to 3
  EXPECT_NEAR(full - at_shoulder, neck, 1e-9 * full);
  EXPECT_GT(at_shoulder, 0.9 * 4 * kPi * 125 / 3 * 0.9);
  // Lying on its side, the bulb below the neck still holds liquid.
  EXPECT_GT(m->capacity({0, kPi / 2, 0}), 0.2 * at_shoulder);
  EXPECT_TRUE(m->inside_cavity({0, 0, 0}));
  EXPECT_TRUE(m->inside_cavity({0, 5, 0}));   // in the neck (C is the box centre)
  EXPECT_FALSE(m->inside_cavity({3, 5, 0}));  // beside the neck
  const double v = 0.6 * full;
  EXPECT_NEAR(m->volume({0.3, 0.2, 0}, m->level({0.3, 0.2, 0}, v)), v, 1e-9 * full);
}

TEST(ObjMesh, StackedBoxesInOneFile) {
  const auto m = parse_shape(kData + "/stacked.obj");
  EXPECT_NEAR(m->capacity({}), 2, 1e-12);
  EXPECT_NEAR(m->lowest({}), -1, 1e-12);
}

TEST(ObjMesh, BrokenMeshesSayWhatIsWrongAndWhere) {
  const auto has = [](const std::string& msg, const std::string& what) {
    return msg.find(what) != std::string::npos;
  };
  std::string e = error_of(kData + "/two_holes.obj");
  EXPECT_TRUE(has(e, "two_holes.obj") && has(e, "open in 2 places")) << e;
  e = error_of(kData + "/closed.obj");
  EXPECT_TRUE(has(e, "closed.obj") && has(e, "closed everywhere")) << e;
  e = error_of(kData + "/nonconvex.obj");
  EXPECT_TRUE(has(e, "nonconvex.obj") && has(e, "'dented'") && has(e, "not convex")) << e;
  e = error_of(kData + "/rim_not_planar.obj");
  EXPECT_TRUE(has(e, "not planar") || has(e, "not convex")) << e;
  e = error_of(kData + "/degenerate.obj");
  EXPECT_TRUE(has(e, "degenerate.obj") && (has(e, "degenerate") || has(e, "non-manifold"))) << e;
  e = error_of(kData + "/overlap.obj");
  EXPECT_TRUE(has(e, "overlap.obj") && has(e, "overlap;")) << e;
  e = error_of(kData + "/no_faces.obj");
  EXPECT_TRUE(has(e, "has no faces")) << e;
  e = error_of(kData + "/missing.obj");
  EXPECT_TRUE(has(e, "missing.obj") && has(e, "cannot read")) << e;
}

TEST(ObjMesh, WallOfABoxMeshIsTheAnalyticBoxWithWall) {
  // The unit box pushed out by 0.1 on every face but the mouth: 1.2 x 1.1 x 1.2 upright
  // (by hand: the rim stays, the bottom drops by 0.1), the same body as box:...,wall=0.1.
  const auto m = parse_shape(kData + "/open_box.obj,wall=0.1");
  const auto b = parse_shape("box:w=1,h=1,d=1,wall=0.1");
  EXPECT_EQ(m->describe(), kData + "/open_box.obj,wall=0.1");
  EXPECT_NEAR(m->capacity_outer({}), 1.2 * 1.1 * 1.2, 1e-12);
  for (const Orientation o : {Orientation{}, Orientation{0.3, 0.2, 0.1}, Orientation{-0.5, 0.7, 2.0}}) {
    EXPECT_NEAR(m->capacity_outer(o), b->capacity_outer(o), 1e-12) << o.theta;
    EXPECT_NEAR(m->lowest_outer(o), b->lowest_outer(o), 1e-12);
    EXPECT_NEAR(m->capacity(o), b->capacity(o), 1e-12);
    for (double f : {0.1, 0.5, 0.9, 1.3}) {
      const double H = m->lowest_outer(o) + f * (m->pour_point(o).y() - m->lowest_outer(o));
      EXPECT_NEAR(m->volume_outer(o, H), b->volume_outer(o, H), 1e-12) << f;
      EXPECT_GE(m->volume_outer(o, H), m->volume(o, H));
    }
  }
  EXPECT_TRUE(m->inside_outer({0, -0.55, 0}));   // in the bottom wall (C is the box centre)
  EXPECT_FALSE(m->inside_outer({0, -0.65, 0}));  // below it
  EXPECT_TRUE(m->inside_outer({0.55, 0, 0}));     // in a side wall
  EXPECT_GT(m->outer_mesh().triangles.size(), 0u);
}

TEST(ObjMesh, WallOfACompositeCountsTheJointOnce) {
  // Two unit boxes stacked, each pushed out by 0.1: their outer bodies overlap in a
  // 1.2 x 0.2 x 1.2 slab at the joint, which v+ counts once -- the same body as the 1 x 2 x 1
  // box with wall 0.1 at every orientation.
  const auto m = parse_shape(kData + "/stacked.obj,wall=0.1");
  const auto b = parse_shape("box:w=1,h=2,d=1,wall=0.1");
  EXPECT_NEAR(m->capacity_outer({}), 1.2 * 2.1 * 1.2, 1e-12);
  for (const Orientation o : {Orientation{0.3, 0.2, 0.1}, Orientation{-0.5, 0.7, 2.0}, Orientation{0, 2.5, 0}}) {
    EXPECT_NEAR(m->capacity_outer(o), b->capacity_outer(o), 1e-12) << o.phi;
    const double H = 0.5 * (m->lowest_outer(o) + m->pour_point(o).y());
    EXPECT_NEAR(m->volume_outer(o, H), b->volume_outer(o, H), 1e-12);
  }
  // The cup: the wall adds volume and never takes liquid room.
  const auto cup = parse_shape(kMeshes + "/cup64.obj,wall=0.2");
  const auto bare = parse_shape(kMeshes + "/cup64.obj");
  const Orientation o{0.2, 0.3, 0};
  EXPECT_GT(cup->capacity_outer(o), bare->capacity_outer(o) + 0.1);
  EXPECT_NEAR(cup->capacity(o), bare->capacity(o), 1e-12);
  EXPECT_NEAR(cup->lowest_outer({}), bare->lowest({}) - 0.2, 1e-12);
}

TEST(ObjMesh, MeshWallOptionsAreChecked) {
  EXPECT_TRUE(error_of(kData + "/open_box.obj,wall=-1").find("wall=-1 must be >= 0") != std::string::npos);
  EXPECT_TRUE(error_of(kData + "/open_box.obj,wal=1").find("unknown parameter 'wal'") != std::string::npos);
  EXPECT_TRUE(error_of(kData + "/open_box.obj,wall=x").find("is not a number") != std::string::npos);
}

TEST(ObjMesh, PourPointOfAPolygonRimIsItsLowestVertex) {
  // The rim's lowest vertex is found by a short walk from a table by direction; it must be
  // the very minimum a scan of every rim vertex finds, at every orientation (and level rims).
  expect_pour_point_is_lowest_rim_vertex(*parse_shape(kMeshes + "/cup64.obj"), 2000, 3);
}
