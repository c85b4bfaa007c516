#pragma once
// Walls for mesh vessels (`path.obj,wall=T`): each convex part's outer body is the part's
// own face planes pushed out by T -- a halfspace intersection, exact for a convex part --
// except the mouth's plane, which stays where it is (the rim does not move, as for the
// analytic shapes). Parts of a composite each get their own outer body; where two of them
// overlap (at a joint), the overlap (the intersection of both sets of planes, also convex)
// is recorded so that v+ counts it once.
#include <string>
#include <vector>

#include "geometry/polyhedron.hpp"
#include "geometry/vessel.hpp"

namespace pourlab::geometry {

/// Fills parts.outer (and parts.outer_overlap) for the cavity parts `cavity`; the part
/// `open_part` has the mouth, its face `open_face` (the constructor's face number).
/// Throws GeometryError (naming `where`) when three parts' walls would overlap.
void add_mesh_walls(VesselParts& parts, const std::vector<const ConvexPolyhedron*>& cavity,
                    int open_part, int open_face, double wall, const std::string& where);

}  // namespace pourlab::geometry
