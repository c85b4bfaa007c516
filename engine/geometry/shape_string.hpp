#pragma once
// Shape strings to vessel parts (shape_string.cpp).
#include <string_view>

#include "geometry/analytic_shapes.hpp"

namespace pourlab::geometry {

/// One analytic shape string ("cylinder:r=4,h=12,wall=0.2"); `whole` is the full string
/// for messages (it differs inside a stack).
VesselParts analytic_parts(std::string_view spec, std::string_view whole, Placement at = {});

}  // namespace pourlab::geometry
