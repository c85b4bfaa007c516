#pragma once
// A generated OBJ bowl for large-mesh tests and the loading benchmark: a hemisphere of
// radius 5 cm open at the top, `rings` x `segs` (about 2 x rings x segs triangles). With
// dent > 0 one vertex of the middle ring is pushed inwards by `dent` cm (not convex).
#include <cmath>
#include <cstdio>
#include <string>

namespace pourlab::geometry::testing {

inline std::string bowl_obj(int rings, int segs, double dent = 0) {
  constexpr double kPi = 3.14159265358979323846;
  std::string out = "o bowl\nv 0 -5 0\n";
  char line[160];
  for (int r = 1; r <= rings; ++r) {
    const double a = 0.5 * kPi * r / rings;
    for (int k = 0; k < segs; ++k) {
      const double b = 2 * kPi * k / segs;
      const double radius = 5 - (r == (rings + 1) / 2 && k == 0 ? dent : 0);
      std::snprintf(line, sizeof line, "v %.12f %.12f %.12f\n", radius * std::sin(a) * std::cos(b),
                    -radius * std::cos(a), radius * std::sin(a) * std::sin(b));
      out += line;
    }
  }
  const auto id = [segs](int r, int k) { return 2 + (r - 1) * segs + (k % segs); };
  for (int k = 0; k < segs; ++k) {
    std::snprintf(line, sizeof line, "f 1 %d %d\n", id(1, k + 1), id(1, k));
    out += line;
  }
  for (int r = 1; r < rings; ++r)
    for (int k = 0; k < segs; ++k) {
      std::snprintf(line, sizeof line, "f %d %d %d\nf %d %d %d\n", id(r, k), id(r, k + 1), id(r + 1, k + 1), id(r, k),
                    id(r + 1, k + 1), id(r + 1, k));
      out += line;
    }
  return out;
}

}  // namespace pourlab::geometry::testing
