// The hard cases of issue 2, each a test: tilt of 90 degrees and beyond, the surface
// coincident with a face, V = 0, V = Vm, V = 1e-12 Vm, a cube on a vertex, V out of range,
// sizes from 1 mm to 10 m, poses near the singular ones, and non-finite input.
#include <gtest/gtest.h>

#include <limits>
#include <numbers>
#include <string>

#include "closed_forms.hpp"

using namespace pourlab::geometry;
using namespace pourlab::geometry::testing;

namespace {
const std::string kShapes[] = {"hemisphere:r=5", "box:w=30,h=30,d=30", "cylinder:r=4,h=12",
                               "frustum:r0=3,r1=4,h=10", "box:w=2,h=1,d=3,wall=0.1",
                               std::string(POURLAB_MESHES) + "/cup64.obj"};
// A level found for a volume is right when the volume is bracketed by the levels a few
// ulps either side: the finest answer a double level can give.
bool bracketed(const Shape& s, const Orientation& o, double h, double v) {
  const double e = 4 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(h));
  return s.volume(o, h - e) <= v && v <= s.volume(o, h + e);
}
constexpr double kHalfPi = std::numbers::pi / 2;
}  // namespace

TEST(HardCases, MouthSidewaysOrDownHoldsNothing) {
  for (const std::string& spec : kShapes) {
    const auto s = parse_shape(spec);
    for (double t : {kHalfPi, kHalfPi + 1e-9, 2.0, 2.5, std::numbers::pi, 4.0}) {
      for (const Orientation o : {Orientation{t, 0, 0}, Orientation{0, t, 0}, Orientation{0, t, 1.0}}) {
        const double vm = s->capacity(o);
        EXPECT_TRUE(std::isfinite(vm));
        EXPECT_NEAR(vm, 0, 1e-9 * s->capacity({})) << spec << " tilt " << t;
        EXPECT_TRUE(std::isfinite(s->level(o, 10)));
        EXPECT_TRUE(std::isfinite(s->volume(o, 0)));
        EXPECT_TRUE(std::isfinite(s->surface_area(o, 0)));
        EXPECT_TRUE(s->pour_point(o).allFinite());
      }
    }
  }
}

TEST(HardCases, NarrowMouthOnItsSideStillHoldsWhatLiesBelowTheMouth) {
  // A cone widening downwards, on its side: the part below the rim keeps liquid (as a bottle
  // does), and the capacity falls continuously to 0 as the mouth turns down.
  for (const char* spec : {"frustum:r0=4,r1=1,h=6", "stack:box:w=4,h=2,d=4;cylinder:r=1,h=3"}) {
    const auto s = parse_shape(spec);
    EXPECT_GT(s->capacity({0, kHalfPi, 0}), 0.01 * s->capacity({})) << spec;
    EXPECT_NEAR(s->capacity({0, std::numbers::pi, 0}), 0, 1e-12) << spec;
  }
}

TEST(HardCases, SurfaceCoincidentWithAFace) {
  const auto s = parse_shape("box:w=2,h=2,d=2");
  EXPECT_EQ(s->volume({}, -1), 0);
  EXPECT_EQ(s->surface_area({}, -1), 0);
  EXPECT_NEAR(s->volume({}, 1), 8, 1e-12);
  EXPECT_NEAR(s->surface_area({}, 1), 4, 1e-12);  // from below: the full top
  EXPECT_NEAR(s->level({}, 8), 1, 1e-12);
  // On its side (90 degrees about z): a face is horizontal at the bottom, and the mouth is
  // vertical: capacity 0.
  const Orientation side{kHalfPi, 0, 0};
  EXPECT_NEAR(s->capacity(side), 0, 1e-12);
  // Tilted 45 degrees about z: the surface through the far edges contains a diagonal face.
  const auto c = parse_shape("cylinder:r=1,h=2");
  EXPECT_NEAR(c->volume({}, -1), 0, 1e-15);
  EXPECT_NEAR(c->volume({}, 1), 2 * std::numbers::pi, 1e-12);
}

TEST(HardCases, ZeroFullAndTinyVolumes) {
  for (const std::string& spec : kShapes) {
    const auto s = parse_shape(spec);
    for (const Orientation o : {Orientation{}, Orientation{0.3, 0.4, 0.5}, Orientation{1.0, 0.2, 0}}) {
      const double vm = s->capacity(o);
      ASSERT_GT(vm, 0) << spec;
      const double lo = s->lowest(o), top = s->pour_point(o).y();
      EXPECT_EQ(s->level(o, 0), lo) << spec;
      EXPECT_EQ(s->level(o, vm), top) << spec;
      const double tiny = 1e-12 * vm;
      const double h = s->level(o, tiny);
      EXPECT_GE(h, lo);
      EXPECT_LT(h, top);
      EXPECT_TRUE(bracketed(*s, o, h, tiny)) << spec;
      const double h2 = s->level(o, vm * (1 - 1e-12));
      EXPECT_LE(h2, top);
      EXPECT_TRUE(bracketed(*s, o, h2, vm * (1 - 1e-12))) << spec;
    }
  }
}

TEST(HardCases, VolumeOutOfRangeIsClamped) {
  const auto s = parse_shape("cylinder:r=4,h=12");
  const Orientation o{0.2, 0.3, 0};
  EXPECT_EQ(s->level(o, -5), s->lowest(o));
  EXPECT_EQ(s->level(o, 1e9), s->pour_point(o).y());
  EXPECT_EQ(s->level(o, -std::numeric_limits<double>::max()), s->lowest(o));
  EXPECT_EQ(s->volume(o, -1e9), 0);
  EXPECT_NEAR(s->volume(o, 1e9), s->capacity(o), 1e-12);
  EXPECT_EQ(s->surface_area(o, 1e9), 0);
}

TEST(HardCases, CubeOnAVertexGrowsAsDepthCubed) {
  // Rotate so the body diagonal points down: phi = 45 deg about x, then theta = atan(1/sqrt2)
  // about z, brings (1,1,1)/sqrt3 to the vertical.
  const auto s = parse_shape("box:w=2,h=2,d=2");
  const Orientation o{std::atan(1 / std::sqrt(2.0)), -std::numbers::pi / 4, 0};
  const double lo = s->lowest(o);
  EXPECT_NEAR(lo, -std::sqrt(3.0), 1e-12);
  // The corner is a trirectangular tetrahedron: V = sqrt(3) d^3 / 2 while the surface
  // reaches none of the three neighbouring vertices (at depth 2 / sqrt 3).
  for (double d : {1e-4, 1e-3, 0.01, 0.1, 0.5, 1.0}) {
    const double expect = std::sqrt(3.0) / 2 * d * d * d;
    EXPECT_NEAR(s->volume(o, lo + d), expect, 1e-9 * expect) << d;
    EXPECT_NEAR(s->level(o, expect) - lo, d, 1e-9 * d) << d;
  }
}

TEST(HardCases, SizesFromAMillimetreToTenMetres) {
  for (double scale : {0.1, 1.0, 100.0, 1000.0}) {
    const std::string cyl = "cylinder:r=" + std::to_string(scale) + ",h=" + std::to_string(3 * scale);
    const std::string hem = "hemisphere:r=" + std::to_string(scale);
    const std::string box = "box:w=" + std::to_string(scale) + ",h=" + std::to_string(scale) +
                            ",d=" + std::to_string(2 * scale);
    for (const std::string& spec : {cyl, hem, box}) {
      const auto s = parse_shape(spec);
      const auto unit = parse_shape(spec == cyl ? "cylinder:r=1,h=3" : spec == hem ? "hemisphere:r=1" : "box:w=1,h=1,d=2");
      const Orientation o{0.3, 0.5, 0.2};
      const double k3 = scale * scale * scale;
      EXPECT_NEAR(s->capacity(o), unit->capacity(o) * k3, 1e-10 * unit->capacity(o) * k3) << spec;
      const double v = 0.37 * s->capacity(o);
      EXPECT_NEAR(s->level(o, v), unit->level(o, v / k3) * scale, 1e-10 * scale) << spec;
    }
  }
}

TEST(HardCases, PosesNearTheSingularOnes) {
  // Near upright, near 90 degrees and near upside down, from both sides: finite, and the
  // capacity approaches its limit.
  for (const std::string& spec : kShapes) {
    const auto s = parse_shape(spec);
    const double upright = s->capacity({});
    for (double e : {1e-15, 1e-12, 1e-9, 1e-6}) {
      for (double sign : {-1.0, 1.0}) {
        const double c = s->capacity({0, sign * e, 0});
        EXPECT_NEAR(c, upright, 1e-4 * upright + 10 * e * std::pow(s->radius(), 3)) << spec << e;
        const double c2 = s->capacity({sign * e, 0, 2.0});
        EXPECT_NEAR(c2, upright, 1e-4 * upright + 10 * e * std::pow(s->radius(), 3)) << spec << e;
        for (double base : {kHalfPi, std::numbers::pi}) {
          const Orientation o{0, base + sign * e, 0};
          EXPECT_TRUE(std::isfinite(s->capacity(o)));
          EXPECT_TRUE(std::isfinite(s->level(o, 1.0)));
          EXPECT_TRUE(s->pour_point(o).allFinite());
          EXPECT_TRUE(std::isfinite(s->lip_width(o, 0.1)));
        }
        const double lvl = s->level({0, sign * e, 0}, 0.5 * upright);
        EXPECT_NEAR(lvl, s->level({}, 0.5 * upright), 1e-5 * s->radius()) << spec;
      }
    }
  }
}

TEST(HardCases, NonFiniteInputThrows) {
  const auto s = parse_shape("cylinder:r=4,h=12");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(s->volume({nan, 0, 0}, 1), GeometryError);
  EXPECT_THROW(s->volume({}, nan), GeometryError);
  EXPECT_THROW(s->level({}, nan), GeometryError);
  EXPECT_THROW(s->level({}, inf), GeometryError);
  EXPECT_THROW(s->capacity({0, inf, 0}), GeometryError);
  EXPECT_THROW(s->pour_point({0, 0, nan}), GeometryError);
  EXPECT_THROW(s->surface_area({}, -inf), GeometryError);
  EXPECT_THROW(s->volume_outer({}, nan), GeometryError);
  EXPECT_THROW(s->lip_width({}, nan), GeometryError);
  EXPECT_THROW(s->level_up(Vec3(nan, 1, 0), 1), GeometryError);
  EXPECT_THROW(s->level_up(Vec3(0, 2, 0), 1), GeometryError);
}
