// Shape strings, the rim, inside tests, meshes, pour point and lip width.
#include <gtest/gtest.h>

#include <numbers>

#include "geometry/geometry.hpp"
#include "shape_checks.hpp"

using namespace pourlab::geometry;
using pourlab::geometry::testing::error_of;

namespace {
constexpr double kPi = std::numbers::pi;

double mesh_volume(const Mesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6;
  return v;
}
}  // namespace

TEST(ShapeString, DescribeRoundTrips) {
  for (const char* spec : {"hemisphere:r=5", "box:w=30,h=30,d=30", "cylinder:r=4,h=12",
                           "frustum:r0=3,r1=4,h=10", "cylinder:r=4,h=12,wall=0.2",
                           "stack:frustum:r0=5,r1=1.5,h=8;cylinder:r=1.5,h=6"}) {
    const auto s = parse_shape(spec);
    EXPECT_EQ(s->describe(), spec);
    EXPECT_EQ(parse_shape(s->describe())->describe(), spec);
  }
  EXPECT_EQ(parse_shape("cylinder:h=12,r=4.0")->describe(), "cylinder:r=4,h=12");
}

TEST(ShapeString, BadStringsSayWhatIsWrong) {
  EXPECT_NE(error_of("").find("empty"), std::string::npos);
  EXPECT_NE(error_of("cone:r=1").find("unknown shape 'cone'"), std::string::npos);
  EXPECT_NE(error_of("cylinder:r=4").find("needs h"), std::string::npos);
  EXPECT_NE(error_of("cylinder:r=4,h=x").find("'x' is not a number"), std::string::npos);
  EXPECT_NE(error_of("cylinder:r=4,h=-1").find("between"), std::string::npos);
  EXPECT_NE(error_of("cylinder:r=4,h=0").find("between"), std::string::npos);
  EXPECT_NE(error_of("cylinder:r=4,h=nan").find("not a number"), std::string::npos);
  EXPECT_NE(error_of("cylinder:r=4,h=inf").find("not a number"), std::string::npos);
  EXPECT_NE(error_of("cylinder:r=4,h=2,q=1").find("unknown parameter 'q'"), std::string::npos);
  EXPECT_NE(error_of("cylinder:r=4,r=2,h=1").find("given twice"), std::string::npos);
  EXPECT_NE(error_of("box:w=1,h=1,d=1,wall=-1").find("wall"), std::string::npos);
  EXPECT_NE(error_of("stack:cylinder:r=1,h=1").find("at least two"), std::string::npos);
  EXPECT_NE(error_of("stack:cylinder:r=1,h=1;hemisphere:r=1").find("bottom part"), std::string::npos);
  EXPECT_NE(error_of("stack:cylinder:r=1,h=1,wall=0.1;cylinder:r=1,h=1").find("wall"), std::string::npos);
  EXPECT_NE(error_of("no/such/file.obj").find("no/such/file.obj"), std::string::npos);
}

TEST(Shapes, CentreAndRadiusFollowTheConventions) {
  EXPECT_NEAR(parse_shape("hemisphere:r=5")->radius(), 5, 1e-12);
  EXPECT_NEAR(parse_shape("box:w=2,h=2,d=2")->radius(), std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(parse_shape("cylinder:r=3,h=8")->radius(), 5, 1e-12);
  // The radius encloses the wall too.
  EXPECT_NEAR(parse_shape("cylinder:r=3,h=8,wall=1")->radius(), std::hypot(4.0, 5.0), 1e-12);
  EXPECT_NEAR(parse_shape("hemisphere:r=5")->lowest({}), -5, 1e-12);
  EXPECT_NEAR(parse_shape("cylinder:r=3,h=8")->lowest({}), -4, 1e-12);
}

TEST(Shapes, RimIsTheMouthCounterClockwiseFromAbove) {
  for (const char* spec : {"cylinder:r=4,h=12", "box:w=3,h=2,d=1", "hemisphere:r=2"}) {
    const auto s = parse_shape(spec);
    const auto& rim = s->rim();
    ASSERT_GE(rim.size(), 4u);
    double area = 0;  // signed area about +y: positive = counter-clockwise seen from above
    for (std::size_t i = 0; i < rim.size(); ++i)
      area += rim[i].cross(rim[(i + 1) % rim.size()]).y() / 2;
    EXPECT_GT(area, 0) << spec;
    for (const Vec3& p : rim) EXPECT_NEAR(p.y(), rim[0].y(), 1e-12);
  }
  EXPECT_NEAR(parse_shape("cylinder:r=4,h=12")->rim()[0].y(), 6, 1e-12);
}

TEST(Shapes, InsideCavityAndOuterBody) {
  const auto s = parse_shape("cylinder:r=4,h=12,wall=0.5");
  EXPECT_TRUE(s->inside_cavity({0, 0, 0}));
  EXPECT_TRUE(s->inside_cavity({3.9, 5.9, 0}));
  EXPECT_FALSE(s->inside_cavity({4.2, 0, 0}));
  EXPECT_TRUE(s->inside_outer({4.2, 0, 0}));
  EXPECT_FALSE(s->inside_outer({4.6, 0, 0}));
  EXPECT_TRUE(s->inside_outer({0, -6.3, 0}));
  EXPECT_FALSE(s->inside_cavity({0, -6.3, 0}));
  EXPECT_FALSE(s->inside_outer({0, 6.1, 0}));
  const auto h = parse_shape("hemisphere:r=5");
  EXPECT_TRUE(h->inside_cavity({0, -4.9, 0}));
  EXPECT_FALSE(h->inside_cavity({0, 0.1, 0}));
  EXPECT_FALSE(h->inside_cavity({4, -4, 0}));
  const auto b = parse_shape("box:w=2,h=2,d=2");
  EXPECT_TRUE(b->inside_cavity({0.99, -0.99, 0.99}));
  EXPECT_FALSE(b->inside_cavity({1.01, 0, 0}));
}

TEST(Shapes, MeshesAreOpenAtTheMouthAndOutward) {
  // Closing the mouth with the rim's fan gives the cavity's volume (outward winding).
  for (const char* spec : {"box:w=3,h=2,d=1", "cylinder:r=2,h=3"}) {
    const auto s = parse_shape(spec);
    Mesh closed = s->cavity_mesh();
    const int base = static_cast<int>(closed.vertices.size());
    closed.vertices.insert(closed.vertices.end(), s->rim().begin(), s->rim().end());
    const int n = static_cast<int>(s->rim().size());
    for (int i = 1; i + 1 < n; ++i) closed.triangles.push_back({base, base + i, base + i + 1});
    const double want = s->capacity({});
    EXPECT_NEAR(mesh_volume(closed), want, 0.01 * want) << spec;
    EXPECT_FALSE(s->outer_mesh().triangles.empty());
  }
}

TEST(Shapes, PourPointIsTheLowestRimPoint) {
  const auto s = parse_shape("cylinder:r=4,h=12");
  // Upright: the rim is level; the point furthest along +z is taken (the limit of phi > 0).
  EXPECT_TRUE(s->pour_point({}).isApprox(Vec3(0, 6, 4), 1e-12));
  // Tilting by phi about x lowers the +z side of the rim.
  const Orientation o{0, 0.3, 0};
  const Vec3 F = s->pour_point(o);
  const Vec3 expect = rotation(o) * Vec3(0, 6, 4);
  EXPECT_TRUE(F.isApprox(expect, 1e-12));
  for (const Vec3& p : s->rim()) EXPECT_GE((rotation(o) * p).y(), F.y() - 1e-12);
  // A box poured over an edge: both corners of that edge are lowest, F is one of them.
  const auto b = parse_shape("box:w=2,h=2,d=2");
  const Orientation ob{0.4, 0.3, 0.2};
  const Vec3 Fb = b->pour_point(ob);
  for (const Vec3& p : b->rim()) EXPECT_GE((rotation(ob) * p).y(), Fb.y() - 1e-12);
}

TEST(Shapes, LipWidthIsTheChordAboveThePourPoint) {
  const double r = 4;
  const auto s = parse_shape("cylinder:r=4,h=12");
  const double alpha = 0.5;
  const Orientation o{0, alpha, 0};
  EXPECT_EQ(s->lip_width(o, 0), 0);
  EXPECT_EQ(s->lip_width(o, -1), 0);
  for (double dz : {1e-4, 0.01, 0.3, 1.0}) {
    const double t = r - dz / std::sin(alpha);  // distance of the chord from the centre
    EXPECT_NEAR(s->lip_width(o, dz), 2 * std::sqrt(r * r - t * t), 1e-9) << dz;
  }
  // Past the widest chord it stays at the diameter.
  EXPECT_NEAR(s->lip_width(o, 10), 8, 1e-12);
  // A box poured over an edge of length d: the crest is that edge from the start.
  const auto b = parse_shape("box:w=2,h=2,d=3");
  EXPECT_NEAR(b->lip_width({0.3, 0, 0}, 0.01), 3, 1e-12);
  EXPECT_NEAR(b->lip_width({0, 0.3, 0}, 0.01), 2, 1e-12);
  // Monotone in dz.
  double last = 0;
  for (double dz = 0.01; dz < 3; dz += 0.05) {
    const double w = s->lip_width({0.2, 0.3, 0.0}, dz);
    EXPECT_GE(w, last - 1e-12);
    last = w;
  }
}

TEST(Shapes, WallAddsItsVolumeToVPlus) {
  const auto s = parse_shape("cylinder:r=4,h=12,wall=0.5");
  const double cavity = kPi * 16 * 12;
  const double outer = kPi * 4.5 * 4.5 * 12.5;
  EXPECT_NEAR(s->capacity({}), cavity, 1e-9 * cavity);
  EXPECT_NEAR(s->capacity_outer({}), outer, 1e-9 * outer);
  EXPECT_NEAR(s->lowest_outer({}), -6.5, 1e-12);
  // Dipped to H = 0 upright: the wall below 0 plus the liquid it holds below 0.
  const double wall_below = kPi * (4.5 * 4.5 - 16) * 6 + kPi * 4.5 * 4.5 * 0.5;
  EXPECT_NEAR(s->volume_outer({}, 0), wall_below + kPi * 16 * 6, 1e-9 * outer);
  // Without a wall v+ is v.
  const auto n = parse_shape("cylinder:r=4,h=12");
  EXPECT_NEAR(n->volume_outer({0.2, 0.1, 0}, 1.0), n->volume({0.2, 0.1, 0}, 1.0), 1e-12);
  // Box and hemisphere walls.
  const auto b = parse_shape("box:w=2,h=2,d=2,wall=0.5");
  EXPECT_NEAR(b->capacity_outer({}), 3 * 2.5 * 3, 1e-9);
  const auto h = parse_shape("hemisphere:r=2,wall=1");
  EXPECT_NEAR(h->capacity_outer({}), 2 * kPi * 27 / 3, 1e-9);
  // A frustum's wall is the slanted side moved out along its normal.
  const auto f = parse_shape("frustum:r0=1,r1=3,h=2,wall=0.1");
  EXPECT_GT(f->capacity_outer({}), f->capacity({}));
}

TEST(Shapes, StackShoulderHasAWall) {
  // A cylinder r=2, h=4 with a neck r=1, h=3 on it, walls 0.1: the lower part's outer body
  // rises 0.1 above the joint to close the shoulder, and the neck's outer body overlaps it
  // there (r = 1.1, 0.1 high), counted once. By hand, upright (full to the rim):
  // pi (2.1^2 x 4.2 + 1.1^2 x 3 - 1.1^2 x 0.1).
  const auto s = parse_shape("stack:cylinder:r=2,h=4,wall=0.1;cylinder:r=1,h=3,wall=0.1");
  const double pi = std::acos(-1.0);
  EXPECT_NEAR(s->capacity_outer({}), pi * (2.1 * 2.1 * 4.2 + 1.1 * 1.1 * 3 - 1.1 * 1.1 * 0.1), 1e-9);
  // The shoulder's wall is solid: a point 0.05 above the joint, beside the neck, is in it.
  const double joint = s->lowest({}) + 4;
  EXPECT_TRUE(s->inside_outer({1.5, joint + 0.05, 0}));
  EXPECT_FALSE(s->inside_outer({1.5, joint + 0.15, 0}));
  EXPECT_FALSE(s->inside_cavity({1.5, joint + 0.05, 0}));
  // v+ never below v, and continuous across the joint's band.
  for (const Orientation o : {Orientation{}, Orientation{0.3, 0.4, 0}}) {
    double last = 0;
    for (int i = 0; i <= 40; ++i) {
      const double H = s->lowest_outer(o) + (s->pour_point(o).y() - s->lowest_outer(o)) * i / 40.0;
      const double vp = s->volume_outer(o, H);
      EXPECT_GE(vp, s->volume(o, H) - 1e-12);
      EXPECT_GE(vp, last - 1e-12);
      last = vp;
    }
  }
  // A bowl under a neck gets a ring: pi (5.1^2 x 0.1 - 1.1^2 x 0.1) more than before.
  const auto b = parse_shape("stack:hemisphere:r=5,wall=0.1;cylinder:r=1,h=2,wall=0.1");
  const double bowl = 2 * pi * 5.1 * 5.1 * 5.1 / 3;
  EXPECT_NEAR(b->capacity_outer({}), bowl + pi * 1.1 * 1.1 * 2 + pi * (5.1 * 5.1 - 1.1 * 1.1) * 0.1, 1e-9);
}
