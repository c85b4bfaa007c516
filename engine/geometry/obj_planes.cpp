// Planar faces of an OBJ part and its convexity check (obj_planes.hpp).
#include "geometry/obj_planes.hpp"

#include <algorithm>
#include <cmath>

namespace pourlab::geometry {
namespace {

// Two unit normals with n1 . n2 > 1 - 1e-9 differ by less than sqrt(2e-9) = 4.48e-5 in
// every component: a cell of 1e-3 per component with a search radius of 5e-5 finds every
// candidate by looking at most one cell further, and usually at one cell only.
constexpr double kNormalCell = 1e-3, kNormalReach = 5e-5;
constexpr double kParallel = 1 - 1e-9;
constexpr std::size_t kScannedPlane = 16;

std::int64_t cell_index(double q) {
  constexpr double kLimit = 4e18;  // beyond int64: every such plane shares the end cell
  if (!(q > -kLimit)) return static_cast<std::int64_t>(-kLimit);
  if (!(q < kLimit)) return static_cast<std::int64_t>(kLimit);
  return static_cast<std::int64_t>(std::floor(q));
}

// Larger parts than this (planes times vertices) are checked for convexity through
// neighbourhoods; smaller ones by every vertex against every plane, as always.
constexpr double kBruteForceWork = 3e7;

}  // namespace

std::size_t FacePlanes::CellHash::operator()(const Cell& c) const {
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (std::int64_t k : c.k) h = (h ^ static_cast<std::uint64_t>(k)) * 0x100000001b3ull + (h >> 29);
  return static_cast<std::size_t>(h);
}

FacePlanes::FacePlanes(const std::vector<Vec3>& v, const Vec3& centroid, double tol)
    : v_(v), centroid_(centroid), tol_(tol) {}

FacePlanes::Cell FacePlanes::cell_of(const Vec3& n, double d) const {
  const double d_cell = 16 * tol_;
  return {{cell_index(n.x() / kNormalCell), cell_index(n.y() / kNormalCell), cell_index(n.z() / kNormalCell),
           cell_index(d / d_cell)}};
}

int FacePlanes::add(const Vec3& n_raw, const std::vector<int>& ids) {
  Vec3 n = n_raw.normalized();
  double d = n.dot(v_[ids[0]]);
  if (n.dot(centroid_) > d) n = -n, d = -d;
  // The cells any plane this polygon may join lies in; of the planes there, the first (in
  // the order found) that holds every vertex -- as the scan over all planes chose it.
  const double d_cell = 16 * tol_, d_reach = 1.01 * tol_;
  std::int64_t lo[4], hi[4];
  for (int a = 0; a < 3; ++a) {
    lo[a] = cell_index((n[a] - kNormalReach) / kNormalCell);
    hi[a] = cell_index((n[a] + kNormalReach) / kNormalCell);
  }
  lo[3] = cell_index((d - d_reach) / d_cell);
  hi[3] = cell_index((d + d_reach) / d_cell);
  int best = -1;
  Cell c;
  for (c.k[0] = lo[0]; c.k[0] <= hi[0]; ++c.k[0])
    for (c.k[1] = lo[1]; c.k[1] <= hi[1]; ++c.k[1])
      for (c.k[2] = lo[2]; c.k[2] <= hi[2]; ++c.k[2])
        for (c.k[3] = lo[3]; c.k[3] <= hi[3]; ++c.k[3]) {
          const auto it = cells_.find(c);
          if (it == cells_.end()) continue;
          for (int k : it->second) {
            if (best >= 0 && k >= best) break;  // each cell's list is in increasing order
            const FacePlane& p = planes_[k];
            if (!(p.n.dot(n) > kParallel && std::abs(p.d - d) <= tol_)) continue;
            bool on = true;
            for (int i : ids) on = on && std::abs(p.n.dot(v_[i]) - p.d) <= tol_;
            if (on) best = k;
          }
        }
  const auto key = [](int plane, int vertex) {
    return (static_cast<std::uint64_t>(plane) << 32) | static_cast<std::uint32_t>(vertex);
  };
  if (best >= 0) {
    // Which vertices the plane has: a scan of its list while it is short (most planes of a
    // curved mesh hold one triangle or two), a set once it is long (a flat face of a fine
    // mesh holds thousands).
    FacePlane& p = planes_[best];
    const bool indexed = p.ids.size() > kScannedPlane;
    for (int i : ids) {
      if (indexed ? !members_.insert(key(best, i)).second : std::find(p.ids.begin(), p.ids.end(), i) != p.ids.end())
        continue;
      p.ids.push_back(i);
      if (!indexed && p.ids.size() > kScannedPlane)
        for (int j : p.ids) members_.insert(key(best, j));
    }
    return best;
  }
  const int k = static_cast<int>(planes_.size());
  planes_.push_back({n, d, ids});
  if (ids.size() > kScannedPlane)
    for (int i : ids) members_.insert(key(k, i));
  cells_[cell_of(n, d)].push_back(k);
  return k;
}

std::optional<double> convexity_violation(const std::vector<Vec3>& v, const std::vector<FacePlane>& planes,
                                          const std::vector<std::array<int, 3>>& triangles,
                                          const std::vector<int>& triangle_plane, double tol) {
  if (static_cast<double>(planes.size()) * static_cast<double>(v.size()) <= kBruteForceWork) {
    for (const FacePlane& p : planes)
      for (const Vec3& x : v) {
        const double out = p.n.dot(x) - p.d;
        if (out > tol) return out;
      }
    return std::nullopt;
  }
  // A large part: across every edge, each triangle's far vertex must lie inside the plane of
  // the triangle on the other side (convex at every edge), and a short climb from each face
  // along increasing height above it must not leave it. A closed surface convex at every
  // edge is convex as a whole (van Heijenoort, "On locally convex manifolds", 1952); the
  // climb catches a dent made of many slight bends. Both are linear in the mesh's size
  // (checking every neighbour of a face's vertices was not: a fan's apex has them all).
  struct Side {
    int lo, hi, triangle, far;
  };
  std::vector<Side> sides;
  sides.reserve(3 * triangles.size());
  for (std::size_t f = 0; f < triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = triangles[f][k], b = triangles[f][(k + 1) % 3], c = triangles[f][(k + 2) % 3];
      sides.push_back({std::min(a, b), std::max(a, b), static_cast<int>(f), c});
    }
  std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) {
    return x.lo < y.lo || (x.lo == y.lo && (x.hi < y.hi || (x.hi == y.hi && x.triangle < y.triangle)));
  });
  for (std::size_t i = 0; i + 1 < sides.size(); ++i) {
    const Side &s = sides[i], &t = sides[i + 1];
    if (s.lo != t.lo || s.hi != t.hi) continue;
    const FacePlane& ps = planes[static_cast<std::size_t>(triangle_plane[s.triangle])];
    const FacePlane& pt = planes[static_cast<std::size_t>(triangle_plane[t.triangle])];
    const double out_t = ps.n.dot(v[t.far]) - ps.d, out_s = pt.n.dot(v[s.far]) - pt.d;
    if (out_t > tol) return out_t;
    if (out_s > tol) return out_s;
  }
  std::vector<std::vector<int>> next(v.size());
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) {
      next[t[k]].push_back(t[(k + 1) % 3]);
      next[t[(k + 1) % 3]].push_back(t[k]);
    }
  constexpr int kClimbLooks = 256;  // neighbours looked at per climb, at most
  for (const FacePlane& p : planes) {
    int at = p.ids[0];
    double height = p.n.dot(v[at]);
    int looks = 0;
    while (looks < kClimbLooks) {
      int up = -1;
      for (int j : next[at]) {
        if (++looks > kClimbLooks) break;
        const double h = p.n.dot(v[j]);
        if (h > height) height = h, up = j;
      }
      if (up < 0) break;
      at = up;
      if (height - p.d > tol) return height - p.d;
    }
  }
  return std::nullopt;
}

}  // namespace pourlab::geometry
