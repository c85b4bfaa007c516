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
bool same_bound(const VesselBounds& x, const VesselBounds& y) {
  return x.lo == y.lo && x.hi == y.hi && x.sphere == y.sphere &&
         (!x.sphere || (x.centre == y.centre && x.radius == y.radius));
}
bool same_bounds(const std::vector<VesselBounds>& a, const std::vector<VesselBounds>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_bound(a[i], b[i])) return false;
  return true;
}

}  // namespace

void BroadPhase::build(const std::vector<VesselBounds>& bounds) {
  // Vessels standing still (every step of `rain`, most of any scene) ask for the same grid
  // step after step: keep it (at 100 cups rebuilding it was 2 % of the step).
  if (same_bounds(bounds, bounds_)) return;
  ++generation_;
  bounds_ = bounds;
  fill(bounds, layout_of(bounds));
}

BroadPhase::Layout BroadPhase::layout_of(const std::vector<VesselBounds>& bounds) {
  Layout l;
  if (bounds.empty()) return l;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  widths_.clear();
  for (const VesselBounds& b : bounds) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
    widths_.push_back(std::max(b.hi.x() - b.lo.x(), b.hi.z() - b.lo.z()));
  }
  l.ymin = down(lo.y());
  l.ymax = up(hi.y());
  // Cells a quarter of a typical vessel across: a cup covers some 5 x 5 cells and the floor
  // between cups standing a little apart is in cells of its own. At most 256 x 256 cells.
  std::nth_element(widths_.begin(), widths_.begin() + static_cast<long>(widths_.size() / 2), widths_.end());
  const double cell_size = std::max({0.25 * widths_[widths_.size() / 2], (hi.x() - lo.x()) / 256.0,
                                     (hi.z() - lo.z()) / 256.0, 1e-3});
  // Two empty cells beyond the boxes on every side: a particle outside the grid is clamped
  // into them, so it is dropped there too (clamped into a border cell holding a cup, every
  // particle falling beyond the cups had to be looked at more closely).
  l.inv_cell = static_cast<float>(1.0 / cell_size);
  l.x0 = down(lo.x() - 2.0 * cell_size);
  l.z0 = down(lo.z() - 2.0 * cell_size);
  l.nx = std::clamp(static_cast<int>(std::ceil((hi.x() - lo.x()) / cell_size)) + 5, 1, 262);
  l.nz = std::clamp(static_cast<int>(std::ceil((hi.z() - lo.z()) / cell_size)) + 5, 1, 262);
  return l;
}

void BroadPhase::fill(const std::vector<VesselBounds>& bounds, const Layout& layout) {
  items_.clear();
  boxes_.clear();
  live_ = 0;
  ymin_ = layout.ymin;
  ymax_ = layout.ymax;
  if (bounds.empty()) {
    cells_.clear();
    used_.clear();
    in_used_.clear();
    nx_ = nz_ = 0;
    return;
  }
  std::vector<Box> fbox(bounds.size());
  for (std::size_t v = 0; v < bounds.size(); ++v)
    for (int a = 0; a < 3; ++a) {
      fbox[v].lo[a] = down(bounds[v].lo[a]);
      fbox[v].hi[a] = up(bounds[v].hi[a]);
    }
  inv_cell_ = layout.inv_cell;
  x0_ = layout.x0;
  z0_ = layout.z0;
  nx_ = layout.nx;
  nz_ = layout.nz;
  // Counting sort into compressed rows, two passes over the boxes' cells. Only the cells
  // some box covers are visited (and cleared again at the next build): cells number up to
  // 262 x 262, and clearing and summing all of them every step was most of a step in a
  // bench of still glasses with one held jug moving. A cell's rows may lie anywhere in
  // items_; within a row the vessels are ascending, as query() needs.
  const std::size_t ncells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(nz_);
  if (cells_.size() != ncells) {
    cells_.assign(ncells, Cell{});
    in_used_.assign(ncells, 0);
  } else {
    for (std::uint32_t c : used_) {
      cells_[c] = Cell{};
      in_used_[c] = 0;
    }
  }
  used_.clear();
  for (const Box& b : fbox) {
    int i0, i1, k0, k1;
    cell_range(b, i0, i1, k0, k1);
    for (int k = k0; k <= k1; ++k)
      for (int i = i0; i <= i1; ++i) {
        const auto c = static_cast<std::size_t>(k * nx_ + i);
        Cell& cell = cells_[c];
        if (cell.end++ == 0) {  // end counts, for now
          used_.push_back(static_cast<std::uint32_t>(c));
          in_used_[c] = 1;
        }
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
  live_ = next;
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

void BroadPhase::update(const std::vector<VesselBounds>& bounds, const std::vector<std::uint32_t>& may_differ) {
  if (bounds.size() != bounds_.size() || nx_ == 0) {
    build(bounds);
    return;
  }
  changed_.clear();
  for (std::uint32_t v : may_differ)
    if (!same_bound(bounds[v], bounds_[v])) changed_.push_back(v);
  if (changed_.empty()) return;  // what build() would keep
  std::sort(changed_.begin(), changed_.end());
  ++generation_;
  // The layout depends on every vessel's bounds (their extent and median width); when it
  // moves, every cell moves, and so does a grid whose lists have been rewritten at the end
  // of items_ until as many entries lie unused as in use.
  const Layout layout = layout_of(bounds);
  if (layout.x0 != x0_ || layout.z0 != z0_ || layout.inv_cell != inv_cell_ || layout.nx != nx_ ||
      layout.nz != nz_ || items_.size() > 2 * live_ + 4096) {
    for (std::uint32_t v : changed_) bounds_[v] = bounds[v];
    fill(bounds, layout);
    return;
  }
  ymin_ = layout.ymin;  // the slab alone does not move the cells
  ymax_ = layout.ymax;
  // The cells a changed vessel's old or new box covers are the only ones whose list or box
  // can differ from build()'s: made again, each as build() makes it (ascending vessels, the
  // box around their boxes, which min and max give whatever the order).
  is_changed_.resize(bounds.size(), 0);
  in_redo_.resize(cells_.size(), 0);
  changed_box_.resize(changed_.size());
  redo_.clear();
  const auto mark = [&](const Box& b) {
    int i0, i1, k0, k1;
    cell_range(b, i0, i1, k0, k1);
    for (int k = k0; k <= k1; ++k)
      for (int i = i0; i <= i1; ++i) {
        const auto c = static_cast<std::uint32_t>(k * nx_ + i);
        if (!in_redo_[c]) {
          in_redo_[c] = 1;
          redo_.push_back(c);
        }
      }
  };
  for (std::size_t j = 0; j < changed_.size(); ++j) {
    const std::uint32_t v = changed_[j];
    is_changed_[v] = 1;
    Box old, now;
    for (int a = 0; a < 3; ++a) {
      old.lo[a] = down(bounds_[v].lo[a]);
      old.hi[a] = up(bounds_[v].hi[a]);
      now.lo[a] = down(bounds[v].lo[a]);
      now.hi[a] = up(bounds[v].hi[a]);
    }
    changed_box_[j] = now;
    mark(old);
    mark(now);
    bounds_[v] = bounds[v];
  }
  for (std::uint32_t c : redo_) {
    in_redo_[c] = 0;
    Cell& cell = cells_[c];
    const int ci = static_cast<int>(c % static_cast<std::uint32_t>(nx_)), ck = static_cast<int>(c / static_cast<std::uint32_t>(nx_));
    const auto covers = [&](const Box& b) {
      int i0, i1, k0, k1;
      cell_range(b, i0, i1, k0, k1);
      return i0 <= ci && ci <= i1 && k0 <= ck && ck <= k1;
    };
    // The unchanged vessels of the old list, with the changed ones whose new box covers the
    // cell merged in at their places.
    row_items_.clear();
    row_boxes_.clear();
    std::size_t j = 0;
    const auto insert_changed_below = [&](std::uint64_t limit) {
      for (; j < changed_.size() && changed_[j] < limit; ++j)
        if (covers(changed_box_[j])) {
          row_items_.push_back(static_cast<int>(changed_[j]));
          row_boxes_.push_back(changed_box_[j]);
        }
    };
    for (std::uint32_t e = cell.begin; e < cell.end; ++e) {
      const auto v = static_cast<std::uint32_t>(items_[e]);
      insert_changed_below(static_cast<std::uint64_t>(v) + 1);
      if (is_changed_[v]) continue;
      row_items_.push_back(items_[e]);
      row_boxes_.push_back(boxes_[e]);
    }
    insert_changed_below(~std::uint64_t{0});
    const std::size_t n = row_items_.size(), old_n = cell.end - cell.begin;
    if (n > old_n) {  // no room where it was: after everything
      cell.begin = static_cast<std::uint32_t>(items_.size());
      items_.resize(items_.size() + n);
      boxes_.resize(boxes_.size() + n);
    }
    cell.end = cell.begin + static_cast<std::uint32_t>(n);
    live_ = live_ + n - old_n;
    cell.box = Box{};
    for (std::size_t k = 0; k < n; ++k) {
      items_[cell.begin + k] = row_items_[k];
      boxes_[cell.begin + k] = row_boxes_[k];
      for (int a = 0; a < 3; ++a) {
        cell.box.lo[a] = std::min(cell.box.lo[a], row_boxes_[k].lo[a]);
        cell.box.hi[a] = std::max(cell.box.hi[a], row_boxes_[k].hi[a]);
      }
    }
    if (n > 0 && !in_used_[c]) {
      in_used_[c] = 1;
      used_.push_back(c);
    }
  }
  for (std::uint32_t v : changed_) is_changed_[v] = 0;
}

bool BroadPhase::same_grid(const BroadPhase& o) const {
  if (!same_bounds(bounds_, o.bounds_)) return false;
  if (ymin_ != o.ymin_ || ymax_ != o.ymax_ || nx_ != o.nx_ || nz_ != o.nz_) return false;
  if (nx_ == 0) return true;
  if (x0_ != o.x0_ || z0_ != o.z0_ || inv_cell_ != o.inv_cell_) return false;
  const auto same_box = [](const Box& a, const Box& b) {
    for (int k = 0; k < 3; ++k)
      if (a.lo[k] != b.lo[k] || a.hi[k] != b.hi[k]) return false;
    return true;
  };
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    const Cell &a = cells_[c], &b = o.cells_[c];
    if (!same_box(a.box, b.box) || a.end - a.begin != b.end - b.begin) return false;
    for (std::uint32_t k = 0; k < a.end - a.begin; ++k)
      if (items_[a.begin + k] != o.items_[b.begin + k] || !same_box(boxes_[a.begin + k], o.boxes_[b.begin + k]))
        return false;
  }
  return true;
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
