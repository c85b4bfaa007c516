#pragma once
// The planar faces of one OBJ part, found from its triangles, and its convexity check
// (obj_mesh.cpp). Both were passes of every triangle over every plane found so far and of
// every plane over every vertex -- quadratic, 10 s for 30k faces. Here a triangle finds its
// plane through a hash of the plane's normal and offset, and a large part is checked for
// convexity through each face's neighbourhood (docs/geometry.md, "OBJ files"); the planes,
// their order and their vertex lists are exactly those of the quadratic passes.
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "geometry/geometry.hpp"

namespace pourlab::geometry {

struct FacePlane {
  Vec3 n;                // unit, away from the part's centroid
  double d;              // n . x = d on the plane
  std::vector<int> ids;  // its vertices, in the order they were first met
};

class FacePlanes {
 public:
  /// `v` the part's vertices, `centroid` their mean, `tol` the distance within which a
  /// point is on a plane.
  FacePlanes(const std::vector<Vec3>& v, const Vec3& centroid, double tol);

  /// Puts the polygon `ids` (normal n_raw, any length) into the first plane that holds all
  /// of it -- parallel within 1e-9 and every vertex within tol -- or into a new plane.
  /// Returns the plane's index.
  int add(const Vec3& n_raw, const std::vector<int>& ids);
  /// Room for about `n` planes (a part's triangle count).
  void reserve(std::size_t n) {
    planes_.reserve(n);
    cells_.reserve(n);
  }

  const std::vector<FacePlane>& planes() const { return planes_; }

 private:
  struct Cell {
    std::int64_t k[4];
    bool operator==(const Cell& o) const { return k[0] == o.k[0] && k[1] == o.k[1] && k[2] == o.k[2] && k[3] == o.k[3]; }
  };
  struct CellHash {
    std::size_t operator()(const Cell& c) const;
  };
  Cell cell_of(const Vec3& n, double d) const;

  const std::vector<Vec3>& v_;
  Vec3 centroid_;
  double tol_;
  std::vector<FacePlane> planes_;
  std::unordered_map<Cell, std::vector<int>, CellHash> cells_;  // cell -> planes, in order
  std::unordered_set<std::uint64_t> members_;                   // (plane << 32) | vertex
};

/// How far the first vertex found outside a plane lies outside it (more than tol), or
/// nothing when the part is convex. `triangles` (each in plane triangle_plane[i]) give the
/// neighbourhoods a large part is checked through.
std::optional<double> convexity_violation(const std::vector<Vec3>& v, const std::vector<FacePlane>& planes,
                                          const std::vector<std::array<int, 3>>& triangles,
                                          const std::vector<int>& triangle_plane, double tol);

}  // namespace pourlab::geometry
