#pragma once
// The analytic vessels of the shape strings (docs/geometry.md): hemisphere, box, cylinder,
// frustum, each with an optional wall. Dimensions in cm, already checked positive.
#include "geometry/vessel.hpp"

namespace pourlab::geometry {

/// Where a part sits: shifted by dy along y (its own centre is at C by default), and whether
/// its wall closes its bottom (false for the upper parts of a stack, which sit on the part
/// below).
struct Placement {
  double dy = 0;
  bool bottom_wall = true;
};

/// Bowl of radius r, rim centre at C. Wall: the ball r + wall below the rim plane.
VesselParts hemisphere_parts(double r, double wall, Placement at = {});
/// Box w (x) by h (y) by d (z), centre at C, open at the top. Wall: sides and bottom.
VesselParts box_parts(double w, double h, double d, double wall, Placement at = {});
/// Frustum of height h, radius r0 at the bottom and r1 at the top, centre at mid-height
/// (a cylinder when r0 = r1). Wall: the slanted side moved out by `wall` along its normal
/// and the bottom moved down by `wall`.
VesselParts frustum_parts(double r0, double r1, double h, double wall, Placement at = {});

}  // namespace pourlab::geometry
