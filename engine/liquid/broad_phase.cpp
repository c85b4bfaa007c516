// The uniform grid of the catch broad phase.
#include "liquid/broad_phase.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pourlab::liquid {

using geometry::Vec3;

double segment_distance2(const Vec3& p0, const Vec3& p1, const Vec3& c) {
  const Vec3 d = p1 - p0;
  const double len2 = d.squaredNorm();
  double t = len2 > 0.0 ? (c - p0).dot(d) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (p0 + t * d - c).squaredNorm();
}

namespace {

/// The float nearest below / above a double (so a float box contains the double one).
float down(double v) {
  const float f = static_cast<float>(v);
  return static_cast<double>(f) <= v ? f : std::nextafter(f, -std::numeric_limits<float>::infinity());
}
float up(double v) {
  const float f = static_cast<float>(v);
  return static_cast<double>(f) >= v ? f : std::nextafter(f, std::numeric_limits<float>::infinity());
}

/// Bit for bit the same bounds (then build() would make the same grid). The sphere's centre
/// and radius count only for a sphere: a box's were once left unset, and the garbage in
/// them rebuilt the grid (and re-sorted every column) at random steps.
bool same_bounds(const std::vector<VesselBounds>& a, const std::vector<VesselBounds>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const VesselBounds &x = a[i], &y = b[i];
    if (x.lo != y.lo || x.hi != y.hi || x.sphere != y.sphere) return false;
    if (x.sphere && (x.centre != y.centre || x.radius != y.radius)) return false;
  }
  return true;
}

}  // namespace

void BroadPhase::build(const std::vector<VesselBounds>& bounds) {
  // Vessels standing still (every step of `rain`, most of any scene) ask for the same grid
  // step after step: keep it (at 100 cups rebuilding it was 2 % of the step).
  if (same_bounds(bounds, bounds_)) return;
  ++generation_;
  bounds_ = bounds;
  items_.clear();
  boxes_.clear();
  if (bounds.empty()) {
    cells_.clear();
    used_.clear();
    ymin_ = 1.0f;
    ymax_ = -1.0f;
    nx_ = nz_ = 0;
    return;
  }
  std::vector<Box> fbox(bounds.size());
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  std::vector<double> widths;
  widths.reserve(bounds.size());
  for (std::size_t v = 0; v < bounds.size(); ++v) {
    const auto& b = bounds[v];
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
    widths.push_back(std::max(b.hi.x() - b.lo.x(), b.hi.z() - b.lo.z()));
    for (int a = 0; a < 3; ++a) {
      fbox[v].lo[a] = down(b.lo[a]);
      fbox[v].hi[a] = up(b.hi[a]);
    }
  }
  ymin_ = down(lo.y());
  ymax_ = up(hi.y());
  // Cells a quarter of a typical vessel across: a cup covers some 5 x 5 cells and the floor
  // between cups standing a little apart is in cells of its own. At most 256 x 256 cells.
  std::nth_element(widths.begin(), widths.begin() + static_cast<long>(widths.size() / 2), widths.end());
  const double cell_size = std::max({0.25 * widths[widths.size() / 2], (hi.x() - lo.x()) / 256.0,
                                     (hi.z() - lo.z()) / 256.0, 1e-3});
  // Two empty cells beyond the boxes on every side: a particle outside the grid is clamped
  // into them, so it is dropped there too (clamped into a border cell holding a cup, every
  // particle falling beyond the cups had to be looked at more closely).
  inv_cell_ = static_cast<float>(1.0 / cell_size);
  x0_ = down(lo.x() - 2.0 * cell_size);
  z0_ = down(lo.z() - 2.0 * cell_size);
  nx_ = std::clamp(static_cast<int>(std::ceil((hi.x() - lo.x()) / cell_size)) + 5, 1, 262);
  nz_ = std::clamp(static_cast<int>(std::ceil((hi.z() - lo.z()) / cell_size)) + 5, 1, 262);
  const auto cell_range = [&](const Box& b, int& i0, int& i1, int& k0, int& k1) {
    i0 = cell(b.lo[0], x0_, nx_);
    i1 = cell(b.hi[0], x0_, nx_);
    k0 = cell(b.lo[2], z0_, nz_);
    k1 = cell(b.hi[2], z0_, nz_);
  };
  // Counting sort into compressed rows, two passes over the boxes' cells. Only the cells
  // some box covers are visited (and cleared again at the next build): cells number up to
  // 262 x 262, and clearing and summing all of them every step was most of a step in a
  // bench of still glasses with one held jug moving. A cell's rows may lie anywhere in
  // items_; within a row the vessels are ascending, as query() needs.
  const std::size_t ncells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(nz_);
  if (cells_.size() != ncells) {
    cells_.assign(ncells, Cell{});
  } else {
    for (std::uint32_t c : used_) cells_[c] = Cell{};
  }
  used_.clear();
  for (const Box& b : fbox) {
    int i0, i1, k0, k1;
    cell_range(b, i0, i1, k0, k1);
    for (int k = k0; k <= k1; ++k)
      for (int i = i0; i <= i1; ++i) {
        const auto c = static_cast<std::size_t>(k * nx_ + i);
        Cell& cell = cells_[c];
        if (cell.end++ == 0) used_.push_back(static_cast<std::uint32_t>(c));  // end counts, for now
        for (int a = 0; a < 3; ++a) {
          cell.box.lo[a] = std::min(cell.box.lo[a], b.lo[a]);
          cell.box.hi[a] = std::max(cell.box.hi[a], b.hi[a]);
        }
      }
  }
  std::uint32_t next = 0;
  for (std::uint32_t c : used_) {
    Cell& cell = cells_[c];
    cell.begin = next;
    next += cell.end;
    cell.end = cell.begin;
  }
  items_.assign(next, 0);
  boxes_.assign(next, Box{});
  for (std::size_t v = 0; v < fbox.size(); ++v) {
    int i0, i1, k0, k1;
    cell_range(fbox[v], i0, i1, k0, k1);
    for (int k = k0; k <= k1; ++k)
      for (int i = i0; i <= i1; ++i) {
        const std::uint32_t e = cells_[static_cast<std::size_t>(k * nx_ + i)].end++;
        items_[e] = static_cast<int>(v);
        boxes_[e] = fbox[v];
      }
  }
}

void BroadPhase::query(const Vec3& p0, const Vec3& p1, std::vector<int>& out) const {
  out.clear();
  if (nx_ == 0) return;
  // p0 and p1 hold float particle positions, so these casts are exact.
  const float lx = static_cast<float>(std::min(p0.x(), p1.x())), hx = static_cast<float>(std::max(p0.x(), p1.x()));
  const float ly = static_cast<float>(std::min(p0.y(), p1.y())), hy = static_cast<float>(std::max(p0.y(), p1.y()));
  const float lz = static_cast<float>(std::min(p0.z(), p1.z())), hz = static_cast<float>(std::max(p0.z(), p1.z()));
  const int i0 = cell(lx, x0_, nx_), i1 = cell(hx, x0_, nx_);
  const int k0 = cell(lz, z0_, nz_), k1 = cell(hz, z0_, nz_);
  const bool one_cell = i0 == i1 && k0 == k1;
  for (int k = k0; k <= k1; ++k) {
    for (int i = i0; i <= i1; ++i) {
      const Cell& c = cells_[static_cast<std::size_t>(k * nx_ + i)];
      if (!c.box.meets(lx, ly, lz, hx, hy, hz)) continue;
      for (std::uint32_t e = c.begin; e < c.end; ++e) {
        if (!boxes_[e].meets(lx, ly, lz, hx, hy, hz)) continue;
        const int v = items_[e];
        const VesselBounds& vb = bounds_[static_cast<std::size_t>(v)];
        if (vb.sphere && segment_distance2(p0, p1, vb.centre) > vb.radius * vb.radius) continue;
        if (!one_cell && std::find(out.begin(), out.end(), v) != out.end()) continue;
        out.push_back(v);
      }
    }
  }
  // Ascending, so the nearest hit's ties go to the lower index whatever the cell order. One
  // cell's list is ascending already (build() fills it in vessel order).
  if (!one_cell) std::sort(out.begin(), out.end());
}

}  // namespace pourlab::liquid
