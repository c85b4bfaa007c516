#pragma once
// Broad phase of the catch test: which vessels can a particle's path this step touch?
//
// Each vessel gets a world box that contains everything its detailed test can answer for
// (catch_particles.cpp): a vessel standing still this step gets the box of its rotated outer
// box (tight for an upright cup); a moving one the box of its swept sphere, and the sphere
// test itself as a second look. The boxes are binned into a uniform grid over x-z with
// cells about half a vessel across, and each cell keeps the heights its vessels span, so a
// particle over bare floor between cups, or above the cups in its cell, is dropped after one
// cell lookup. A particle outside the slab of heights all vessels occupy (most of a falling
// stream) is dropped before that with two compares.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

#include "geometry/geometry.hpp"

namespace pourlab::liquid {

struct VesselBounds {
  geometry::Vec3 lo, hi;            // world box, already padded for float rounding
  bool sphere = false;              // moving: also test the swept sphere
  geometry::Vec3 centre;            //   centre Cm and radius of that sphere
  double radius = 0;
};

class BroadPhase {
 public:
  void build(const std::vector<VesselBounds>& bounds);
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
    if (!c.meets(lx, ly, lz, hx, hy, hz)) return false;
    for (std::uint32_t e = c.begin; e < c.end; ++e) {
      const Box& b = boxes_[e];
      if (hx >= b.lo[0] && lx <= b.hi[0] && hy >= b.lo[1] && ly <= b.hi[1] && hz >= b.lo[2] && lz <= b.hi[2])
        return true;
    }
    return false;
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
    return (i0 != cell(hx, x0_, nx_)) | (k0 != cell(hz, z0_, nz_)) | c.meets(lx, ly, lz, hx, hy, hz);
  }
  /// Fills `out` with the vessels (ascending) whose bounds the segment p0 -> p1 can touch.
  void query(const geometry::Vec3& p0, const geometry::Vec3& p1, std::vector<int>& out) const;

 private:
  struct Cell {
    // The box around its vessels' boxes (empty: +inf and -inf, which no finite path
    // meets): most particles in a cup's border cells pass beside the cup, and this answers
    // for them without walking the list.
    float lo[3] = {kInf, kInf, kInf}, hi[3] = {-kInf, -kInf, -kInf};
    std::uint32_t begin = 0, end = 0;  // into items_ and boxes_
    bool meets(float lx, float ly, float lz, float hx, float hy, float hz) const {
      return (hx >= lo[0]) & (lx <= hi[0]) & (hy >= lo[1]) & (ly <= hi[1]) & (hz >= lo[2]) & (lz <= hi[2]);
    }
  };
  static constexpr float kInf = std::numeric_limits<float>::infinity();
  struct Box {
    float lo[3], hi[3];  // a vessel's box in float, rounded outwards
  };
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
  std::vector<VesselBounds> bounds_;
  float ymin_ = 1.0f, ymax_ = -1.0f;  // empty: rejects everything
  float x0_ = 0, z0_ = 0, inv_cell_ = 1;
  int nx_ = 0, nz_ = 0;
  std::vector<Cell> cells_;
  std::vector<int> items_;   // vessel indices, ascending within a cell
  std::vector<Box> boxes_;   // their boxes, beside them
};

/// Squared distance from point c to the segment p0 -> p1.
double segment_distance2(const geometry::Vec3& p0, const geometry::Vec3& p1,
                         const geometry::Vec3& c);

}  // namespace pourlab::liquid
