// Walls for mesh vessels (see mesh_wall.hpp).
#include "geometry/mesh_wall.hpp"

#include <memory>

#include "geometry/halfspace.hpp"

namespace pourlab::geometry {
namespace {

// The part's planes, pushed out by `wall` except the mouth's.
std::vector<HalfSpace> pushed_planes(const ConvexPolyhedron& p, int open_face, double wall) {
  std::vector<HalfSpace> planes;
  for (const auto& f : p.faces()) planes.push_back({f.normal, f.offset + (f.input == open_face ? 0.0 : wall)});
  return planes;
}

std::unique_ptr<ConvexPolyhedron> body(const std::vector<HalfSpace>& planes, double size, int open_plane) {
  PolyhedronLoops loops = intersect_halfspaces(planes, size);
  if (loops.faces.empty()) return nullptr;
  auto poly = std::make_unique<ConvexPolyhedron>(std::move(loops.vertices), loops.faces);
  for (std::size_t i = 0; i < loops.plane.size(); ++i)
    if (open_plane >= 0 && loops.plane[i] == open_plane) poly->set_open_face(static_cast<int>(i));
  return poly;
}

}  // namespace

void add_mesh_walls(VesselParts& parts, const std::vector<const ConvexPolyhedron*>& cavity,
                    int open_part, int open_face, double wall, const std::string& where) {
  double size = 0;
  for (const auto* c : cavity) size = std::max(size, c->reach());
  size += 2 * wall;
  std::vector<std::vector<HalfSpace>> planes;
  for (std::size_t k = 0; k < cavity.size(); ++k) {
    const int open = static_cast<int>(k) == open_part ? open_face : -1;
    planes.push_back(pushed_planes(*cavity[k], open, wall));
    // The plane index of the open face, for the outer mesh to leave the mouth open.
    int open_plane = -1;
    for (std::size_t i = 0; i < cavity[k]->faces().size(); ++i)
      if (cavity[k]->faces()[i].input == open) open_plane = static_cast<int>(i);
    auto outer = body(planes.back(), size, open_plane);
    if (!outer) throw GeometryError(where + ": wall: a part's outer body is empty");
    parts.outer.push_back(std::move(outer));
  }
  const auto joined = [&](std::initializer_list<std::size_t> ids) {
    std::vector<HalfSpace> all;
    for (std::size_t k : ids) all.insert(all.end(), planes[k].begin(), planes[k].end());
    return body(all, size, -1);
  };
  const double tiny = 1e-12 * size * size * size;
  for (std::size_t i = 0; i < cavity.size(); ++i)
    for (std::size_t j = i + 1; j < cavity.size(); ++j) {
      auto overlap = joined({i, j});
      if (!overlap || overlap->volume() <= tiny) continue;
      for (std::size_t k = j + 1; k < cavity.size(); ++k) {
        auto triple = joined({i, j, k});
        if (triple && triple->volume() > tiny)
          throw GeometryError(where + ": wall: the walls of three objects overlap in one place; "
                              "walls support composites whose parts meet at most pairwise");
      }
      parts.outer_overlap.push_back(std::move(overlap));
    }
}

}  // namespace pourlab::geometry
