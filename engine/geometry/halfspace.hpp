#pragma once
// The convex polyhedron {p : n_i . p <= d_i for every i} (a halfspace intersection), as
// vertices and face loops. Walls use it: a convex cavity's face planes pushed out by the wall
// thickness T bound its outer body exactly, and two walled parts' outer bodies overlap in
// the intersection of both sets of planes.
#include <vector>

#include "geometry/geometry.hpp"

namespace pourlab::geometry {

struct HalfSpace {
  Vec3 n;    // outward unit normal
  double d;  // n . p <= d inside
};

struct PolyhedronLoops {
  std::vector<Vec3> vertices;
  std::vector<std::vector<int>> faces;  // counter-clockwise seen from outside
  std::vector<int> plane;               // per face: its index in the planes given
};

/// The intersection of the halfspaces, all of whose points lie within `size` of the origin
/// (a box of that half-width starts the clipping). A plane that only touches the body
/// contributes no face. Empty (no faces) when the intersection has no interior; throws
/// GeometryError when it is not bounded by the planes (some of the box is left).
PolyhedronLoops intersect_halfspaces(const std::vector<HalfSpace>& planes, double size);

}  // namespace pourlab::geometry
