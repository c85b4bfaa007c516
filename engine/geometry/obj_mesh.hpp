#pragma once
// Vessels from OBJ files: each object (o or g) is one convex part; together they are a
// composite vessel. Exactly one part is open -- its single boundary loop, which must be
// planar, is the mouth -- and every other part is closed. A mesh that is not what it
// claims (unreadable, open in several places, non-manifold, degenerate, not convex, parts
// overlapping) throws GeometryError naming the file, the object and the problem.
#include <string>

#include "geometry/vessel.hpp"

namespace pourlab::geometry {

/// The mesh is moved so that C, the centre of its bounding box, is the origin. With
/// wall > 0 the parts get outer bodies (mesh_wall.hpp).
VesselParts obj_parts(const std::string& path, double wall = 0);

}  // namespace pourlab::geometry
