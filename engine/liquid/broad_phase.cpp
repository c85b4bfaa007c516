// The uniform grid of the catch broad phase.
#include "liquid/broad_phase.hpp"

#include <algorithm>
#include <cmath>

namespace pourlab::liquid {

using geometry::Vec3;

double segment_distance2(const Vec3& p0, const Vec3& p1, const Vec3& c) {
  const Vec3 d = p1 - p0;
  const double len2 = d.squaredNorm();
  double t = len2 > 0.0 ? (c - p0).dot(d) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (p0 + t * d - c).squaredNorm();
}

void BroadPhase::build(const std::vector<SweptSphere>& spheres) {
  spheres_ = spheres;
  items_.clear();
  cell_start_.clear();
  if (spheres.empty()) {
    ymin_ = 1.0f;
    ymax_ = -1.0f;
    nx_ = nz_ = 0;
    return;
  }
  double xmin = 1e300, xmax = -1e300, zmin = 1e300, zmax = -1e300, ylo = 1e300, yhi = -1e300;
  double rmax = 0;
  for (const auto& s : spheres) {
    xmin = std::min(xmin, s.centre.x() - s.radius);
    xmax = std::max(xmax, s.centre.x() + s.radius);
    zmin = std::min(zmin, s.centre.z() - s.radius);
    zmax = std::max(zmax, s.centre.z() + s.radius);
    ylo = std::min(ylo, s.centre.y() - s.radius);
    yhi = std::max(yhi, s.centre.y() + s.radius);
    rmax = std::max(rmax, s.radius);
  }
  // Widen the slab by a float's rounding so a float particle on its edge is not rejected.
  const double pad = 1e-4 * (1.0 + std::max(std::abs(ylo), std::abs(yhi)));
  ymin_ = static_cast<float>(ylo - pad);
  ymax_ = static_cast<float>(yhi + pad);
  // Cells about one vessel across: a sphere overlaps at most four; capped at 256 x 256.
  cell_ = std::max({2.0 * rmax, (xmax - xmin) / 256.0, (zmax - zmin) / 256.0, 1e-3});
  x0_ = xmin;
  z0_ = zmin;
  nx_ = std::max(1, static_cast<int>(std::ceil((xmax - xmin) / cell_)));
  nz_ = std::max(1, static_cast<int>(std::ceil((zmax - zmin) / cell_)));
  const auto cell_range = [&](const SweptSphere& s, int& i0, int& i1, int& k0, int& k1) {
    i0 = std::clamp(static_cast<int>(std::floor((s.centre.x() - s.radius - x0_) / cell_)), 0, nx_ - 1);
    i1 = std::clamp(static_cast<int>(std::floor((s.centre.x() + s.radius - x0_) / cell_)), 0, nx_ - 1);
    k0 = std::clamp(static_cast<int>(std::floor((s.centre.z() - s.radius - z0_) / cell_)), 0, nz_ - 1);
    k1 = std::clamp(static_cast<int>(std::floor((s.centre.z() + s.radius - z0_) / cell_)), 0, nz_ - 1);
  };
  // Counting sort into compressed rows: two passes, no per-cell allocations.
  std::vector<int> count(static_cast<std::size_t>(nx_ * nz_) + 1, 0);
  for (const auto& s : spheres) {
    int i0, i1, k0, k1;
    cell_range(s, i0, i1, k0, k1);
    for (int k = k0; k <= k1; ++k)
      for (int i = i0; i <= i1; ++i) ++count[static_cast<std::size_t>(k * nx_ + i) + 1];
  }
  for (std::size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
  cell_start_ = count;
  items_.assign(static_cast<std::size_t>(count.back()), 0);
  for (std::size_t v = 0; v < spheres.size(); ++v) {
    int i0, i1, k0, k1;
    cell_range(spheres[v], i0, i1, k0, k1);
    for (int k = k0; k <= k1; ++k)
      for (int i = i0; i <= i1; ++i) items_[static_cast<std::size_t>(count[static_cast<std::size_t>(k * nx_ + i)]++)] = static_cast<int>(v);
  }
}

void BroadPhase::query(const Vec3& p0, const Vec3& p1, std::vector<int>& out) const {
  out.clear();
  if (nx_ == 0) return;
  if (std::max(p0.x(), p1.x()) < x0_ || std::min(p0.x(), p1.x()) > x0_ + nx_ * cell_ ||
      std::max(p0.z(), p1.z()) < z0_ || std::min(p0.z(), p1.z()) > z0_ + nz_ * cell_)
    return;
  const auto cell_of = [&](double v, double origin, int n) {
    return std::clamp(static_cast<int>(std::floor((v - origin) / cell_)), 0, n - 1);
  };
  const int i0 = cell_of(std::min(p0.x(), p1.x()), x0_, nx_);
  const int i1 = cell_of(std::max(p0.x(), p1.x()), x0_, nx_);
  const int k0 = cell_of(std::min(p0.z(), p1.z()), z0_, nz_);
  const int k1 = cell_of(std::max(p0.z(), p1.z()), z0_, nz_);
  for (int k = k0; k <= k1; ++k) {
    for (int i = i0; i <= i1; ++i) {
      const auto c = static_cast<std::size_t>(k * nx_ + i);
      for (int e = cell_start_[c]; e < cell_start_[c + 1]; ++e) {
        const int v = items_[static_cast<std::size_t>(e)];
        if (std::find(out.begin(), out.end(), v) != out.end()) continue;
        const auto& s = spheres_[static_cast<std::size_t>(v)];
        if (segment_distance2(p0, p1, s.centre) <= s.radius * s.radius) out.push_back(v);
      }
    }
  }
  std::sort(out.begin(), out.end());
}

}  // namespace pourlab::liquid
