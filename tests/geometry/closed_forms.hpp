#pragma once
// Independent closed forms the engine is checked against (not the engine's own method).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/geometry.hpp"

namespace pourlab::geometry::testing {

constexpr double kPi = std::numbers::pi;

// Volume of {x in [0,a]x[0,b]x[0,c] : n.x <= s} by inclusion-exclusion over the corners:
// (1 / (6 n1 n2 n3)) sum_v (-1)^|v| max(0, s - n.v)^3, valid for n with no zero component;
// negative components are reflected first. Falls back to the 2-D form when n3 = 0.
inline double box_below_plane(Vec3 dims, Vec3 n, double s) {
  for (int i = 0; i < 3; ++i)
    if (n[i] < 0) {  // x -> dims - x
      s -= n[i] * dims[i];
      n[i] = -n[i];
    }
  const bool flat_z = n.z() < 1e-9;
  double sum = 0;
  for (int m = 0; m < (flat_z ? 4 : 8); ++m) {
    Vec3 v((m & 1) ? dims.x() : 0, (m & 2) ? dims.y() : 0, (m & 4) ? dims.z() : 0);
    const int bits = ((m & 1) != 0) + ((m & 2) != 0) + ((m & 4) != 0);
    const double t = std::max(0.0, s - n.dot(v));
    sum += (bits % 2 ? -1 : 1) * (flat_z ? t * t : t * t * t);
  }
  if (flat_z) return dims.z() * sum / (2 * n.x() * n.y());
  return sum / (6 * n.x() * n.y() * n.z());
}

// Circular segment {t < c} of a disk of radius R.
inline double segment(double R, double c) {
  if (c >= R) return kPi * R * R;
  if (c <= -R) return 0;
  return R * R * std::acos(-c / R) + c * std::sqrt(R * R - c * c);
}

// Hemisphere (19), upright: v1(H) = pi (-H^3 + 3 r^2 H + 2 r^3) / 3, evaluated in its
// factored form pi (H + r)^2 (2r - H) / 3, which does not cancel near the bottom.
inline double hemisphere_upright(double r, double H) {
  return kPi * (H + r) * (H + r) * (2 * r - H) / 3;
}
// Spherical cap of depth d: pi d^2 (3R - d) / 3 (any tilt while the rim is not reached).
inline double cap(double R, double d) { return kPi * d * d * (3 * R - d) / 3; }
// Hemisphere capacity at tilt alpha: (pi R^3 / 3)(1 - sin a)^2 (2 + sin a).
inline double hemisphere_capacity(double R, double alpha) {
  const double s = std::sin(alpha);
  return kPi * R * R * R / 3 * (1 - s) * (1 - s) * (2 + s);
}

// Cylinder of radius R, length L tilted by alpha, level H (from its centre):
// while the surface cuts only the side wall, V = pi R^2 x with x = H / cos(alpha) + L / 2;
// while it cuts the bottom but not the top, the hoof volume
// tan(alpha) [c0 seg(R, c0) + (2/3)(R^2 - c0^2)^(3/2)], c0 = (H + cos(a) L/2) / sin(a).
inline double cylinder_side(double R, double L, double alpha, double H) {
  return kPi * R * R * (H / std::cos(alpha) + L / 2);
}
inline double cylinder_hoof(double R, double L, double alpha, double H) {
  const double c0 = (H + std::cos(alpha) * L / 2) / std::sin(alpha);
  return std::tan(alpha) *
         (c0 * segment(R, c0) + 2.0 / 3.0 * std::pow(std::max(0.0, R * R - c0 * c0), 1.5));
}

}  // namespace pourlab::geometry::testing
