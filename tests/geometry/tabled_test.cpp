// Tables: within the tolerance asked for (measured on samples the build did not see),
// exact where tables would not pay, and the same hard-case behaviour as the exact shapes.
#include <gtest/gtest.h>

#include <limits>
#include <numbers>

#include "geometry/geometry.hpp"

using namespace pourlab::geometry;

TEST(Tabled, WithinToleranceOnUnseenSamples) {
  // Whatever tabled() returns is within the tolerance on samples its build did not see
  // (allowing 2x for the sample's luck), or is the exact shape itself.
  for (const char* spec : {"cylinder:r=4,h=12", "hemisphere:r=5", "box:w=3,h=5,d=2",
                           "frustum:r0=3,r1=4,h=10"}) {
    const auto exact = parse_shape(spec);
    for (double tol : {3e-2, 3e-3}) {
      const auto t = tabled(exact, tol);
      if (t == exact) continue;
      const TableError e = table_error(*t, *exact, 500, 99);
      EXPECT_LE(e.max, 2 * tol) << spec;
      EXPECT_LE(e.mean, e.max);
    }
    EXPECT_NE(tabled(exact, 3e-2), exact) << spec;  // coarse tables always pay
  }
}

TEST(Tabled, ExactWhenTablesWouldNotPay) {
  const auto exact = parse_shape("cylinder:r=4,h=12");
  EXPECT_EQ(tabled(exact, 0), exact);
  EXPECT_EQ(tabled(exact, 1e-12), exact);
  EXPECT_THROW(tabled(exact, -1), GeometryError);
  EXPECT_THROW(tabled(exact, std::numeric_limits<double>::quiet_NaN()), GeometryError);
}

TEST(Tabled, ForwardsWhatIsNotTabledAndKeepsTheHardCases) {
  const auto exact = parse_shape("box:w=2,h=2,d=2,wall=0.1");
  const auto t = tabled_at(exact, 16, 16);
  const Orientation o{0.3, 0.2, 0.1};
  EXPECT_EQ(t->describe(), exact->describe());
  EXPECT_TRUE(t->pour_point(o).isApprox(exact->pour_point(o)));
  EXPECT_EQ(t->capacity_outer(o), exact->capacity_outer(o));
  EXPECT_EQ(t->lip_width(o, 0.1), exact->lip_width(o, 0.1));
  EXPECT_EQ(t->rim().size(), exact->rim().size());
  for (double tilt : {std::numbers::pi / 2, 2.0, std::numbers::pi}) {
    const Orientation side{0, tilt, 0};
    EXPECT_NEAR(t->capacity(side), 0, 1e-6);
    EXPECT_TRUE(std::isfinite(t->level(side, 1)));
  }
  EXPECT_EQ(t->level(o, 0), std::min(t->level(o, 0), exact->pour_point(o).y()));
  EXPECT_EQ(t->level(o, 1e9), exact->pour_point(o).y());
  EXPECT_THROW(t->level(o, std::numeric_limits<double>::quiet_NaN()), GeometryError);
  EXPECT_THROW(t->volume({std::numeric_limits<double>::infinity(), 0, 0}, 1), GeometryError);
  // Monotone in V.
  double last = -1e9;
  for (int i = 0; i <= 100; ++i) {
    const double h = t->level(o, t->capacity(o) * i / 100.0);
    EXPECT_GE(h, last - 1e-9);
    last = h;
  }
}

TEST(Tabled, FlatFacedVesselsReachTheIssuesTolerance) {
  // A box: singular (conical) where its faces are level, which the graded grid, the level
  // table dense at both ends and the lid-centroid gradients bring within 1e-4 of capacity
  // in 16 MB; checked on samples the build did not see, and v agreeing with h.
  const auto exact = parse_shape("box:w=3,h=5,d=2");
  const auto t = tabled(exact, 1e-4);
  ASSERT_NE(t, exact);
  const TableError e = table_error(*t, *exact, 500, 12345);
  EXPECT_LE(e.max, 2e-4);
  EXPECT_LT(e.mean, 1e-5);
  for (const Orientation o : {Orientation{}, Orientation{0.3, 0.2, 0.1}, Orientation{-0.6, 0.4, 2.0}}) {
    const double vm = t->capacity(o);
    for (double f : {0.1, 0.5, 0.9}) {
      const double h = t->level(o, f * vm);
      EXPECT_NEAR(t->volume(o, h), f * vm, 1e-9 * vm);
      EXPECT_NEAR(exact->volume(o, h), f * vm, 1e-4 * exact->capacity({}));
    }
  }
}
