#pragma once
// CPU geometry for one frame, in world coordinates: meshes posed, the liquid body (a cavity
// cut by its surface plane and capped), slices of a mesh by a plane (marks, cut-outs) and
// thin tubes (rims, marks, taps). Private to engine/render.
#include <Eigen/Core>

#include <functional>
#include <vector>

#include "geometry/geometry.hpp"

namespace pourlab::render {

struct BodyDraw;  // render.hpp

/// One vertex as uploaded: world position and normal (float; GL wants floats).
struct Vertex {
  float px, py, pz;
  float nx, ny, nz;
};
using Triangles = std::vector<Vertex>;  // three vertices per triangle
using Segment = std::array<Eigen::Vector3d, 2>;

/// The mesh's triangles posed in the world (flat normals), appended to `out`.
void add_posed_mesh(const geometry::Mesh& mesh, const geometry::Pose& pose, Triangles& out);

/// The part of the posed mesh below world y = level, appended to `body`, and the cap (the
/// liquid surface) appended to `cap`: the cut's segments fanned from their centroid, facing
/// up. The fan is exact for convex cavities and for any section that is star-shaped about
/// its centroid (the cross-sections of the vessels we ship).
void add_clipped_below(const geometry::Mesh& mesh, const geometry::Pose& pose, double level,
                       Triangles& body, Triangles& cap);

/// The same below any plane (through `point`, unit `normal` pointing out of the liquid): a
/// sloshing surface (docs/slosh.md). add_clipped_below is kept for the level plane, so a
/// still surface is drawn exactly as before.
void add_clipped_below_plane(const geometry::Mesh& mesh, const geometry::Pose& pose, const Eigen::Vector3d& point,
                             const Eigen::Vector3d& normal, Triangles& body, Triangles& cap);

/// A flowing body's surface and its sides along the basin's edges (body_mesh.cpp).
void add_body_surface(const BodyDraw& body, Triangles& out);

/// The segments where the posed mesh crosses world y = level.
std::vector<Segment> slice_world(const geometry::Mesh& mesh, const geometry::Pose& pose,
                                 double level);
/// The segments where the mesh crosses its own plane y = height (vessel frame), posed.
std::vector<Segment> slice_vessel(const geometry::Mesh& mesh, const geometry::Pose& pose,
                                  double height);

/// The polygon cut by a horizontal plane through the posed mesh, fanned from the centroid
/// (the footprint of a dipped vessel on the surface it is dipped into).
void add_section(const std::vector<Segment>& segments, double y, Triangles& out);

/// A square tube of half-width `radius` from a to b (a line that stays visible at any width
/// the core profile allows, which is only 1 px).
void add_tube(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, Triangles& out);
/// An axis-aligned box from `lo` to `hi` (world), its six faces with outward flat normals.
void add_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Triangles& out);
/// A closed round cylinder of `radius` from a to b with `segments` sides, smooth normals on
/// its side and flat caps (the sets' tap bodies and handles: steel shows its roundness).
void add_cylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, int segments,
                  Triangles& out);
/// A thin round tube from a to b drawn as a ribbon facing `eye` (two triangles; ends
/// extended by the radius so a polyline's pieces overlap at the joints), `pad(p)` wider on
/// each side than the tube (one pixel's width in world units at p) so that the edge pixels
/// the tube partly covers are drawn too. Each vertex's normal slot holds s * side, side the
/// unit vector across the ribbon and s = +-(radius + pad) / radius: interpolated, its length
/// is the distance from the axis in radii, from which the line program shades a round tube
/// and computes each pixel's coverage of it (analytic antialiasing).
void add_ribbon(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                const Eigen::Vector3d& eye, const std::function<double(const Eigen::Vector3d&)>& pad,
                Triangles& out);

/// World points of a closed rim polygon (vessel frame) under `pose`.
std::vector<Eigen::Vector3d> posed_points(const std::vector<Eigen::Vector3d>& points,
                                          const geometry::Pose& pose);

}  // namespace pourlab::render
