#pragma once
// Gauss-Legendre nodes and weights on [0, 1], computed once per owner (no global table):
// the roots of P_n by Newton's method from Tricomi's estimate, weights 2 / ((1-x^2) P_n'^2).
#include <array>
#include <cmath>
#include <numbers>

#include "core/angles.hpp"

namespace pourlab::geometry {

template <int N>
struct GaussLegendre {
  std::array<double, N> node{};    // in (0, 1)
  std::array<double, N> weight{};  // sum to 1

  GaussLegendre() {
    for (int i = 0; i < N; ++i) {
      double x = std::cos(kPi * (i + 0.75) / (N + 0.5));
      double dp = 1;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1, p1 = x;
        for (int k = 2; k <= N; ++k) {
          const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = N * (x * p1 - p0) / (x * x - 1);
        const double dx = p1 / dp;
        x -= dx;
        if (std::abs(dx) < 1e-16) break;
      }
      node[i] = 0.5 * (1 - x);
      weight[i] = 1.0 / ((1 - x * x) * dp * dp);  // = (2 / ((1-x^2) P'^2)) / 2 on [0, 1]
    }
  }
};

}  // namespace pourlab::geometry
