#pragma once
// Comparing pictures with a tolerance, and small colour probes, for the rendering tests.
#include <cmath>
#include <cstdlib>
#include <string>

#include "render/render.hpp"

namespace pourlab::render::testing {

struct Difference {
  double mean_abs = 0;        // mean |a - b| over all channels, 0..255
  double fraction_over = 0;   // fraction of pixels with a channel off by more than `limit`
};

inline Difference compare(const Image& a, const Image& b, int limit = 24) {
  Difference d;
  if (a.width != b.width || a.height != b.height) return {255, 1};
  long long sum = 0, over = 0;
  const std::size_t n = static_cast<std::size_t>(a.width) * a.height;
  for (std::size_t i = 0; i < n; ++i) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int diff = std::abs(int(a.rgba[4 * i + c]) - int(b.rgba[4 * i + c]));
      sum += diff;
      worst = std::max(worst, diff);
    }
    if (worst > limit) ++over;
  }
  d.mean_abs = static_cast<double>(sum) / (3.0 * static_cast<double>(n));
  d.fraction_over = static_cast<double>(over) / static_cast<double>(n);
  return d;
}

inline double luminance(const std::array<std::uint8_t, 4>& p) {
  return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

/// The liquid's blue: blue well above red (the default kind is (0.25, 0.5, 0.95)).
inline bool is_blue_liquid(const std::array<std::uint8_t, 4>& p) {
  return p[2] > 120 && p[2] > p[0] + 60;
}
/// A mark's red: red well above green and blue.
inline bool is_mark_red(const std::array<std::uint8_t, 4>& p) {
  return p[0] > 110 && p[0] > p[1] + 50 && p[0] > p[2] + 50;
}

/// The row (top = 0) where world height y appears at the centre column, for a camera that
/// looks horizontally along -z from eye height `eye_y` at distance `dist`.
inline double row_of_height(double y, double eye_y, double dist, double fov_y_deg, int height) {
  const double t = std::tan(fov_y_deg * 0.5 * 3.14159265358979 / 180.0);
  return height * 0.5 - (y - eye_y) / (dist * t) * height * 0.5;
}

}  // namespace pourlab::render::testing
