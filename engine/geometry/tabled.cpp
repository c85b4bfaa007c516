// tabled(): interpolated tables over tilt and level (in progress: until they land, every
// tolerance is served by the exact shape, which is always within tolerance).
#include "geometry/geometry.hpp"

namespace pourlab::geometry {

std::shared_ptr<const Shape> tabled(std::shared_ptr<const Shape> exact, double tolerance) {
  if (!(tolerance >= 0)) throw GeometryError("tabled: tolerance must be a number >= 0");
  return exact;
}

}  // namespace pourlab::geometry
