#pragma once
// Broad phase of the catch test: which vessels can a particle's path this step touch?
//
// Each vessel gets a world box that contains everything its detailed test can answer for
// (catch_particles.cpp): a vessel standing still this step gets the box of its rotated outer
// box (tight for an upright cup); a moving one the box of its swept sphere, and the sphere
// test itself as a second look. The boxes are binned into a uniform grid over x-z with
// cells about a quarter of a vessel across and two empty cells around, and each cell keeps
// the box around its vessels' boxes, so a particle over bare floor between cups, beside a
// cup in its border cells or above the cups is dropped after one cell lookup. A particle
// outside the slab of heights all vessels occupy (most of a falling stream) is dropped
// before that with two compares.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "geometry/geometry.hpp"

namespace pourlab::liquid {

struct VesselBounds {
  geometry::Vec3 lo, hi;            // world box, already padded for float rounding
  bool sphere = false;              // moving: also test the swept sphere
  geometry::Vec3 centre = geometry::Vec3::Zero();  //   centre Cm and radius of that sphere
                                    //   (zero when unused: same_bounds compares it)
  double radius = 0;
};

class BroadPhase {
 public:
  /// The grid of these bounds (kept as it is when they are the ones it was built from).
  void build(const std::vector<VesselBounds>& bounds);
  /// The same grid as build(bounds), cell for cell, when only the vessels in `may_differ`
  /// (ascending) can have bounds other than those of the last build or update: only the
  /// cells their old and new boxes cover are made again (a bench of still glasses with one
  /// held jug moving rebuilt every cup's cells every step, a third of its step). The grid
  /// is laid out again from scratch when its cells' size or origin change with the bounds.
  void update(const std::vector<VesselBounds>& bounds, const std::vector<std::uint32_t>& may_differ);
  /// For tests: the same grid as `other` (layout, slab, and every cell's box and list).
  bool same_grid(const BroadPhase& other) const;
  /// True when no vessel's box reaches the heights [min(y0,y1), max(y0,y1)].
  bool reject(float y0, float y1) const {
    return ((y0 > ymax_) & (y1 > ymax_)) | ((y0 < ymin_) & (y1 < ymin_));  // no branches
  }
  /// The heights [slab_min, slab_max] every vessel's box lies within (empty: min > max).
  float slab_min() const { return ymin_; }
  float slab_max() const { return ymax_; }
  /// False when the segment p0 -> p1 (the float particle state) can touch no vessel's
  /// bounds: its x-z box lies in one cell and misses that cell's heights or each box listed
  /// there. True otherwise (query() decides). Inline: the particle pass asks it of every
  /// particle inside the slab, most of which are over bare floor or above their cell's cups.
  bool may_touch(float x0, float y0, float z0, float x1, float y1, float z1) const {
    if (nx_ == 0) return false;
    const float lx = std::min(x0, x1), hx = std::max(x0, x1);
    const float lz = std::min(z0, z1), hz = std::max(z0, z1);
    const int i0 = cell(lx, x0_, nx_), k0 = cell(lz, z0_, nz_);
    if (i0 != cell(hx, x0_, nx_) || k0 != cell(hz, z0_, nz_)) return true;
    const Cell& c = cells_[static_cast<std::size_t>(k0 * nx_ + i0)];
    const float ly = std::min(y0, y1), hy = std::max(y0, y1);
    if (!c.box.meets(lx, ly, lz, hx, hy, hz)) return false;
    for (std::uint32_t e = c.begin; e < c.end; ++e)
      if (boxes_[e].meets(lx, ly, lz, hx, hy, hz)) return true;
    return false;
  }
  /// How many grids build() has made: it changes whenever the grid (and so any answer
  /// below) may have changed, and only then.
  std::uint64_t generation() const { return generation_; }
  /// True when a vertical path at (x, z), at any heights, can touch no vessel's bounds:
  /// (x, z) lies outside the x-z extent of the box around its cell's vessels, or there
  /// are no vessels. may_touch and cell_may_touch then answer false for it whatever its
  /// heights, so while the grid stands it needs no catch test, only the landing test
  /// (the particle pass's columns, column_particles.cpp).
  bool column_clear(float x, float z) const {
    if (nx_ == 0) return true;
    const Box& b = cells_[static_cast<std::size_t>(cell(z, z0_, nz_) * nx_ + cell(x, x0_, nx_))].box;
    return !b.meets(x, -kInf, z, x, kInf, z);  // the whole vertical line through (x, z)
  }
  /// column_clear of the four points (x[k], z[k]), k < 4, as the low four bits: the same
  /// operations lane by lane with SSE2, so the same answers (sorting a tap's births into
  /// the columns one call at a time was a tenth of the `rain` step).
  unsigned column_clear4(const float* x, const float* z) const {
#if defined(__SSE2__)
    if (nx_ == 0) return 0xfu;
    const __m128 ax = _mm_loadu_ps(x), az = _mm_loadu_ps(z);
    const Cell* c[4];
    cells_of(cells4(ax, x0_, nx_), cells4(az, z0_, nz_), c);
    // A box's heights never exclude the whole vertical line (lo <= +inf, hi >= -inf, the
    // empty box's too), so only x and z are compared.
    const __m128 meets =
        _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(ax, lane(c, 0, 0)), _mm_cmple_ps(ax, lane(c, 1, 0))),
                   _mm_and_ps(_mm_cmpge_ps(az, lane(c, 0, 2)), _mm_cmple_ps(az, lane(c, 1, 2))));
    return ~static_cast<unsigned>(_mm_movemask_ps(meets)) & 0xfu;
#else
    unsigned bits = 0;
    for (int k = 0; k < 4; ++k) bits |= static_cast<unsigned>(column_clear(x[k], z[k])) << k;
    return bits;
#endif
  }
  /// Whether the grid has any cell (there are vessels): cell_may_touch needs it.
  bool has_cells() const { return nx_ > 0; }
  /// A superset of may_touch for a path inside the slab, without a branch: false only when
  /// its x-z box lies in one cell and misses the box around that cell's vessels. The particle
  /// pass asks it first of every particle it marked (in the rain benchmark some 1 in 9 a
  /// step, and 3 in 4 of them answered here): the branches of may_touch mispredicted about
  /// as often as they went either way. Needs has_cells().
  bool cell_may_touch(float x0, float y0, float z0, float x1, float y1, float z1) const {
    const float lx = std::min(x0, x1), hx = std::max(x0, x1);
    const float lz = std::min(z0, z1), hz = std::max(z0, z1);
    const float ly = std::min(y0, y1), hy = std::max(y0, y1);
    const int i0 = cell(lx, x0_, nx_), k0 = cell(lz, z0_, nz_);
    const Cell& c = cells_[static_cast<std::size_t>(k0 * nx_ + i0)];
    return (i0 != cell(hx, x0_, nx_)) | (k0 != cell(hz, z0_, nz_)) | c.box.meets(lx, ly, lz, hx, hy, hz);
  }
  /// cell_may_touch of four particles at once: bit k of the result answers for the path
  /// (x0, y0, z0)[j[k]] -> (x1, y1, z1)[j[k]]. With SSE2 the same operations lane by lane,
  /// so the same answers, in about half the instructions of four calls (the filter was most
  /// of the pass's own time). Needs has_cells().
  unsigned cell_may_touch4(const float* x0, const float* y0, const float* z0, const float* x1, const float* y1,
                           const float* z1, const std::uint32_t* j) const {
#if defined(__SSE2__)
    const auto gather = [j](const float* a) { return _mm_setr_ps(a[j[0]], a[j[1]], a[j[2]], a[j[3]]); };
    const __m128 ax0 = gather(x0), ax1 = gather(x1), ay0 = gather(y0), ay1 = gather(y1);
    const __m128 az0 = gather(z0), az1 = gather(z1);
    const __m128 lx = _mm_min_ps(ax0, ax1), hx = _mm_max_ps(ax0, ax1);
    const __m128 ly = _mm_min_ps(ay0, ay1), hy = _mm_max_ps(ay0, ay1);
    const __m128 lz = _mm_min_ps(az0, az1), hz = _mm_max_ps(az0, az1);
    const __m128i i0 = cells4(lx, x0_, nx_), k0 = cells4(lz, z0_, nz_);
    const __m128i same = _mm_and_si128(_mm_cmpeq_epi32(i0, cells4(hx, x0_, nx_)), _mm_cmpeq_epi32(k0, cells4(hz, z0_, nz_)));
    const Cell* c[4];
    cells_of(i0, k0, c);
    const __m128 meets = _mm_and_ps(
        _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(hx, lane(c, 0, 0)), _mm_cmple_ps(lx, lane(c, 1, 0))),
                   _mm_and_ps(_mm_cmpge_ps(hy, lane(c, 0, 1)), _mm_cmple_ps(ly, lane(c, 1, 1)))),
        _mm_and_ps(_mm_cmpge_ps(hz, lane(c, 0, 2)), _mm_cmple_ps(lz, lane(c, 1, 2))));
    const unsigned cross = ~static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(same))) & 0xfu;
    return cross | static_cast<unsigned>(_mm_movemask_ps(meets));
#else
    unsigned bits = 0;
    for (int k = 0; k < 4; ++k)
      bits |= static_cast<unsigned>(cell_may_touch(x0[j[k]], y0[j[k]], z0[j[k]], x1[j[k]], y1[j[k]], z1[j[k]])) << k;
    return bits;
#endif
  }
  /// Fills `out` with the vessels (ascending) whose bounds the segment p0 -> p1 can touch.
  void query(const geometry::Vec3& p0, const geometry::Vec3& p1, std::vector<int>& out) const;

 private:
  static constexpr float kInf = std::numeric_limits<float>::infinity();
  struct Box {
    // In float, rounded outwards. Empty by default: +inf and -inf, which no finite path
    // meets.
    float lo[3] = {kInf, kInf, kInf}, hi[3] = {-kInf, -kInf, -kInf};
    /// Does the box [l, h] meet this one? Without branches.
    bool meets(float lx, float ly, float lz, float hx, float hy, float hz) const {
      return (hx >= lo[0]) & (lx <= hi[0]) & (hy >= lo[1]) & (ly <= hi[1]) & (hz >= lo[2]) & (lz <= hi[2]);
    }
  };
  struct Cell {
    // The box around its vessels' boxes: most particles in a cup's border cells pass beside
    // the cup, and this answers for them without walking the list.
    Box box;
    std::uint32_t begin = 0, end = 0;  // into items_ and boxes_
  };
#if defined(__SSE2__)
  /// cell(), lane by lane.
  __m128i cells4(__m128 v, float origin, int n) const {
    const __m128 t = _mm_mul_ps(_mm_sub_ps(v, _mm_set1_ps(origin)), _mm_set1_ps(inv_cell_));
    return _mm_cvttps_epi32(_mm_min_ps(_mm_max_ps(t, _mm_setzero_ps()), _mm_set1_ps(static_cast<float>(n - 1))));
  }
  /// The four cells of columns i[k] and rows k[k] (from cells4).
  void cells_of(__m128i i, __m128i k, const Cell** c) const {
    alignas(16) std::int32_t is[4], ks[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(is), i);
    _mm_store_si128(reinterpret_cast<__m128i*>(ks), k);
    for (int j = 0; j < 4; ++j) c[j] = &cells_[static_cast<std::size_t>(ks[j] * nx_ + is[j])];
  }
  /// Corner `hi` (0: lo, 1: hi), axis `a` of four cells' boxes as one vector.
  static __m128 lane(const Cell* const* c, int hi, int a) {
    return hi == 0 ? _mm_setr_ps(c[0]->box.lo[a], c[1]->box.lo[a], c[2]->box.lo[a], c[3]->box.lo[a])
                   : _mm_setr_ps(c[0]->box.hi[a], c[1]->box.hi[a], c[2]->box.hi[a], c[3]->box.hi[a]);
  }
#endif
  /// The cell of coordinate v, in float arithmetic both for the vessels' boxes and for the
  /// particles, so a point inside a box is always in one of the box's cells (rounding is
  /// monotone). Clamped before truncating, which is then the floor (cheaper than std::floor).
  /// (Particle positions are finite: the world checks what it is given.)
  int cell(float v, float origin, int n) const {
    // min/max, not branches: particles land on both sides of the clamps at random, and a
    // mispredicted branch costs more than the whole computation. std::min/std::max on
    // floats compiled to branches (they must return an operand when one is NaN), so SSE's
    // minss/maxss directly where there is SSE.
    const float t = (v - origin) * inv_cell_, top = static_cast<float>(n - 1);
#if defined(__SSE2__)
    const float c = _mm_cvtss_f32(_mm_min_ss(_mm_max_ss(_mm_set_ss(t), _mm_setzero_ps()), _mm_set_ss(top)));
#else
    const float c = std::min(std::max(t, 0.0f), top);
#endif
    return static_cast<int>(c);
  }
  /// Where the cells lie for a set of bounds: what build() derives from all of them.
  struct Layout {
    float ymin = 1.0f, ymax = -1.0f;
    float x0 = 0, z0 = 0, inv_cell = 1;
    int nx = 0, nz = 0;
  };
  Layout layout_of(const std::vector<VesselBounds>& bounds);
  void fill(const std::vector<VesselBounds>& bounds, const Layout& layout);
  /// The cells [i0, i1] x [k0, k1] a float box covers.
  void cell_range(const Box& b, int& i0, int& i1, int& k0, int& k1) const {
    i0 = cell(b.lo[0], x0_, nx_);
    i1 = cell(b.hi[0], x0_, nx_);
    k0 = cell(b.lo[2], z0_, nz_);
    k1 = cell(b.hi[2], z0_, nz_);
  }
  std::vector<VesselBounds> bounds_;
  std::uint64_t generation_ = 0;
  float ymin_ = 1.0f, ymax_ = -1.0f;  // empty: rejects everything
  float x0_ = 0, z0_ = 0, inv_cell_ = 1;
  int nx_ = 0, nz_ = 0;
  std::vector<Cell> cells_;
  std::vector<std::uint32_t> used_;  // the cells some box covers (build() clears only them)
  std::vector<std::uint8_t> in_used_;  // per cell: listed in used_
  std::vector<int> items_;   // vessel indices, ascending within a cell
  std::vector<Box> boxes_;   // their boxes, beside them
  std::size_t live_ = 0;     // entries of items_ some cell's range holds (update() leaves
                             //   the rest behind, and lays out afresh when they pile up)
  // update()'s scratch: the vessels whose bounds changed (ascending), a flag per vessel,
  // their new boxes, the cells to make again (and a flag per cell), a cell's new list.
  std::vector<std::uint32_t> changed_;
  std::vector<std::uint8_t> is_changed_;
  std::vector<Box> changed_box_;
  std::vector<std::uint32_t> redo_;
  std::vector<std::uint8_t> in_redo_;
  std::vector<int> row_items_;
  std::vector<Box> row_boxes_;
  std::vector<double> widths_;
};

/// Squared distance from point c to the segment p0 -> p1.
double segment_distance2(const geometry::Vec3& p0, const geometry::Vec3& p1,
                         const geometry::Vec3& c);

}  // namespace pourlab::liquid
