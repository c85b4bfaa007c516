#pragma once
// Broad phase of the catch test: which vessels can a particle's path this step touch?
// Each vessel is a swept bounding sphere (see catch_particles.cpp for why it is
// conservative); the spheres are binned into a uniform grid over x-z, so a particle looks
// at one or a few cells whatever the number of vessels. A particle outside the slab of
// heights the vessels occupy (most of a falling stream) is rejected with two compares.
#include <vector>

#include <Eigen/Geometry>

#include "geometry/geometry.hpp"

namespace pourlab::liquid {

struct SweptSphere {
  geometry::Vec3 centre;
  double radius = 0;
};

class BroadPhase {
 public:
  void build(const std::vector<SweptSphere>& spheres);
  /// True when no vessel's sphere reaches the heights [min(y0,y1), max(y0,y1)].
  bool reject(float y0, float y1) const {
    return (y0 > ymax_ && y1 > ymax_) || (y0 < ymin_ && y1 < ymin_);
  }
  /// Appends to `out` (cleared first) the vessels whose sphere the segment comes within.
  void query(const geometry::Vec3& p0, const geometry::Vec3& p1, std::vector<int>& out) const;

 private:
  std::vector<SweptSphere> spheres_;
  float ymin_ = 1.0f, ymax_ = -1.0f;  // empty: rejects everything
  double x0_ = 0, z0_ = 0, cell_ = 1;
  int nx_ = 0, nz_ = 0;
  std::vector<int> cell_start_;  // nx_ * nz_ + 1 offsets into items_
  std::vector<int> items_;
};

/// Squared distance from point c to the segment p0 -> p1.
double segment_distance2(const geometry::Vec3& p0, const geometry::Vec3& p1,
                         const geometry::Vec3& c);

}  // namespace pourlab::liquid
