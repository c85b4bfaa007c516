// The general method (plane clipping, exact integration over the axis) against the paper's
// closed forms (19), (20) and the tilted box, cylinder and hemisphere: 1e-9 relative.
#include <gtest/gtest.h>

#include "closed_forms.hpp"

using namespace pourlab::geometry;
using namespace pourlab::geometry::testing;

namespace {
constexpr double kRel = 1e-9;
double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }
}  // namespace

TEST(ClosedForms, HemisphereUprightEquation19) {
  const auto s = parse_shape("hemisphere:r=5");
  for (double H = -4.999; H < 0; H += 0.0731) EXPECT_LT(rel(s->volume({}, H), hemisphere_upright(5, H)), kRel) << H;
  EXPECT_LT(rel(s->capacity({}), 2 * kPi * 125 / 3), kRel);
}

TEST(ClosedForms, HemisphereTiltedIsACapAndItsCapacity) {
  const auto s = parse_shape("hemisphere:r=5");
  for (double alpha : {0.05, 0.3, 0.7, 1.1, 1.5}) {
    const Orientation o{0.0, alpha, 0.0};
    EXPECT_LT(rel(s->capacity(o), hemisphere_capacity(5, alpha)), kRel) << alpha;
    const double lo = s->lowest(o);
    EXPECT_NEAR(lo, -5, 1e-12);
    const double top = s->pour_point(o).y();
    for (double f = 0.02; f < 1; f += 0.07) {
      const double H = lo + f * (top - lo);
      EXPECT_LT(rel(s->volume(o, H), cap(5, H - lo)), kRel) << alpha << " " << f;
    }
  }
}

TEST(ClosedForms, CubeUprightEquation20) {
  const auto s = parse_shape("box:w=30,h=30,d=30");
  for (double H = -14.9; H < 15; H += 0.37) EXPECT_LT(rel(s->volume({}, H), 900 * (H + 15)), kRel) << H;
  EXPECT_LT(rel(s->capacity({}), 27000), kRel);
}

TEST(ClosedForms, TiltedBoxAgainstInclusionExclusion) {
  const auto s = parse_shape("box:w=3,h=5,d=2");
  const Vec3 dims(3, 5, 2);
  for (const Orientation o : {Orientation{0.2, 0.3, 0.4}, Orientation{0.7, -0.2, 1.9},
                              Orientation{-0.4, 0.6, -2.5}, Orientation{1.0, 0.9, 0.3}}) {
    const Vec3 u = up_in_vessel(o);
    const double lo = s->lowest(o), top = s->pour_point(o).y();
    ASSERT_LT(lo, top);
    for (double f = 0.01; f <= 1.0; f += 0.033) {
      const double H = lo + f * (top - lo);
      const double expect = box_below_plane(dims, u, H + u.dot(dims / 2));
      EXPECT_LT(rel(s->volume(o, H), expect), kRel) << f;
    }
    EXPECT_LT(rel(s->capacity(o), box_below_plane(dims, u, top + u.dot(dims / 2))), kRel);
  }
}

TEST(ClosedForms, TiltedCylinderSideWallAndCapacity) {
  const double R = 4, L = 12;
  const auto s = parse_shape("cylinder:r=4,h=12");
  for (double alpha : {0.01, 0.2, 0.5, 0.9}) {  // tan(alpha) <= L / 2R = 1.5
    const Orientation o{alpha, 0, 0};
    EXPECT_LT(rel(s->capacity(o), kPi * R * R * (L - R * std::tan(alpha))), kRel) << alpha;
    // Levels where the ellipse stays on the side wall: |y*| + R tan(alpha) <= L / 2.
    const double span = L / 2 - R * std::tan(alpha);
    for (double t = -0.95; t <= 0.95; t += 0.1) {
      const double H = t * span * std::cos(alpha);
      EXPECT_LT(rel(s->volume(o, H), cylinder_side(R, L, alpha, H)), kRel) << alpha << " " << t;
    }
  }
}

TEST(ClosedForms, TiltedCylinderHoof) {
  const double R = 4, L = 12;
  const auto s = parse_shape("cylinder:r=4,h=12");
  for (double alpha : {0.3, 0.8, 1.2, 1.5}) {
    const Orientation o{0, alpha, 0};
    const double lo = s->lowest(o);
    // Up to the level where the surface meets the side at the far bottom edge.
    const double hoof_top = lo + 2 * R * std::sin(alpha);
    const double top = std::min(hoof_top, s->pour_point(o).y());
    for (double f = 0.02; f < 1; f += 0.06) {
      const double H = lo + f * (top - lo);
      EXPECT_LT(rel(s->volume(o, H), cylinder_hoof(R, L, alpha, H)), kRel) << alpha << " " << f;
    }
  }
}

TEST(ClosedForms, SurfaceAreaIsTheDerivativeOfVolume) {
  for (const char* spec : {"box:w=3,h=5,d=2", "cylinder:r=2,h=6", "frustum:r0=1,r1=3,h=4",
                           "hemisphere:r=3", "frustum:r0=3,r1=1,h=4"}) {
    const auto s = parse_shape(spec);
    const Orientation o{0.4, 0.5, 0.6};
    const double lo = s->lowest(o), top = s->pour_point(o).y();
    for (double f = 0.1; f < 0.95; f += 0.1) {
      const double H = lo + f * (top - lo), e = 1e-5 * (top - lo);
      const double dv = (s->volume(o, H + e) - s->volume(o, H - e)) / (2 * e);
      EXPECT_NEAR(s->surface_area(o, H), dv, 1e-6 * std::max(1.0, dv)) << spec << " " << f;
    }
  }
}

TEST(ClosedForms, UprightFrustumAndCylinderAsFrustum) {
  const auto f = parse_shape("frustum:r0=3,r1=4,h=10");
  EXPECT_LT(rel(f->capacity({}), kPi * 10 * (9 + 12 + 16) / 3), kRel);
  const auto c = parse_shape("cylinder:r=4,h=12");
  const auto g = parse_shape("frustum:r0=4,r1=4,h=12");
  const Orientation o{0.3, 0.8, 0.1};
  for (double H = -7; H < 7; H += 0.5) EXPECT_NEAR(c->volume(o, H), g->volume(o, H), 1e-12 * 603);
}
