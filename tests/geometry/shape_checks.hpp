#pragma once
// Checks several geometry tests share: the message a bad shape string gives, and that a
// polygon rim's pour point is the lowest rim vertex a scan finds.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "geometry/geometry.hpp"

namespace pourlab::geometry::testing {

/// The GeometryError message parse_shape(spec) gives, or "" when it parses.
inline std::string error_of(const std::string& spec) {
  try {
    parse_shape(spec);
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "";
}

/// Over `count` orientations (upright first, then random ones from `seed`): the pour point's
/// height is the very minimum of the rim's vertices' heights.
inline void expect_pour_point_is_lowest_rim_vertex(const Shape& m, int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> a(-3.2, 3.2);
  for (int i = 0; i < count; ++i) {
    const Orientation o = i == 0 ? Orientation{} : Orientation{a(rng), a(rng), a(rng)};
    const Vec3 u = up_in_vessel(o);
    double lowest = u.dot(m.rim()[0]);
    for (const Vec3& p : m.rim()) lowest = std::min(lowest, u.dot(p));
    ASSERT_EQ(m.pour_point(o).y(), lowest) << i;
  }
}

}  // namespace pourlab::geometry::testing
