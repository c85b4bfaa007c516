#pragma once
// Composite vessels from a shape string: `stack:PART;PART;...`, analytic convex parts
// stacked bottom to top along the axis, each sitting on the one below (a flask:
// `stack:frustum:r0=5,r1=1.5,h=8;cylinder:r=1.5,h=6`). The cavity is their union (the
// parts' interiors are disjoint by construction), the mouth is the top part's, and C is the
// centre of the stack's height on the axis.
#include <string_view>

#include "geometry/vessel.hpp"

namespace pourlab::geometry {

VesselParts stack_parts(std::string_view spec);

}  // namespace pourlab::geometry
