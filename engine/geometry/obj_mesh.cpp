// OBJ meshes to convex parts, with the checks that make them trustworthy (obj_mesh.hpp).
#include "geometry/obj_mesh.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>
#include <sstream>

#include "core/errors.hpp"
#include "core/file_io.hpp"
#include "geometry/mesh_wall.hpp"
#include "geometry/obj_planes.hpp"
#include "geometry/obj_text.hpp"
#include "geometry/polyhedron.hpp"

namespace pourlab::geometry {
namespace {

struct RawPart {
  std::string name;
  std::vector<Vec3> vertices;                 // local
  std::vector<std::vector<int>> faces;        // convex polygons, outward CCW
  int mouth_face = -1;                        // index in faces, or -1 when closed
  std::vector<int> mouth_loop;                // local indices
};

std::string fmt(double x) {
  std::ostringstream s;
  s.precision(3);
  s << x;
  return s.str();
}

// Sorts the vertices of a planar convex polygon counter-clockwise about n.
std::vector<int> order_loop(const std::vector<Vec3>& v, std::vector<int> ids, const Vec3& n) {
  Vec3 c = Vec3::Zero();
  for (int i : ids) c += v[i];
  c /= static_cast<double>(ids.size());
  const Vec3 e1 = (n.unitOrthogonal()).normalized();
  const Vec3 e2 = n.cross(e1);
  std::sort(ids.begin(), ids.end(), [&](int a, int b) {
    const Vec3 da = v[a] - c, db = v[b] - c;
    return std::atan2(da.dot(e2), da.dot(e1)) < std::atan2(db.dot(e2), db.dot(e1));
  });
  return ids;
}

RawPart build_part(const std::string& file, const std::string& name,
                   const std::vector<Vec3>& global, const std::vector<std::array<int, 3>>& tris) {
  const std::string where = file + ": object '" + name + "'";
  RawPart part;
  part.name = name;
  std::unordered_map<int, int> local;  // global index -> local, numbered as first met
  local.reserve(tris.size());
  auto id = [&](int g) {
    auto [it, fresh] = local.emplace(g, static_cast<int>(part.vertices.size()));
    if (fresh) part.vertices.push_back(global[g]);
    return it->second;
  };
  std::vector<std::array<int, 3>> t;
  for (const auto& tri : tris) t.push_back({id(tri[0]), id(tri[1]), id(tri[2])});
  const auto& v = part.vertices;
  Vec3 lo = v[0], hi = v[0];
  for (const Vec3& p : v) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double scale = (hi - lo).norm();
  if (!(scale > 0)) throw GeometryError(where + ": has no extent (all vertices coincide)");
  const double tol = 1e-6 * scale;

  // Degenerate faces and the edge graph: every edge as (low, high, whether a face runs it
  // low -> high), sorted, so each undirected edge's uses are neighbours.
  struct Edge {
    int lo, hi;
    bool forward;
  };
  std::vector<Edge> edges;
  edges.reserve(3 * t.size());
  for (std::size_t f = 0; f < t.size(); ++f) {
    const Vec3 n = (v[t[f][1]] - v[t[f][0]]).cross(v[t[f][2]] - v[t[f][0]]);
    if (!(n.norm() > 1e-12 * scale * scale))
      throw GeometryError(where + ": face " + std::to_string(f + 1) +
                          " is degenerate (zero area or repeated vertex)");
    for (int k = 0; k < 3; ++k) {
      const int a = t[f][k], b = t[f][(k + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), a < b});
    }
  }
  std::sort(edges.begin(), edges.end(),
            [](const Edge& x, const Edge& y) { return x.lo < y.lo || (x.lo == y.lo && x.hi < y.hi); });
  std::map<int, int> next;  // boundary edges a -> b
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    const std::size_t n = j - i;
    if (n > 2)
      throw GeometryError(where + ": an edge is shared by " + std::to_string(n) +
                          " faces (non-manifold)");
    if (n == 1) {
      const int from = edges[i].forward ? edges[i].lo : edges[i].hi;
      const int to = edges[i].forward ? edges[i].hi : edges[i].lo;
      if (next.count(from))
        throw GeometryError(where + ": its open boundary touches itself (not a simple loop)");
      next[from] = to;
    }
    i = j;
  }
  // Boundary loops.
  std::vector<std::vector<int>> loops;
  std::map<int, bool> seen;
  for (const auto& [start, _] : next) {
    if (seen[start]) continue;
    std::vector<int> loop;
    int at = start;
    while (!seen[at]) {
      seen[at] = true;
      loop.push_back(at);
      const auto it = next.find(at);
      if (it == next.end())
        throw GeometryError(where + ": its open boundary does not close into a loop");
      at = it->second;
    }
    loops.push_back(loop);
  }
  if (loops.size() > 1)
    throw GeometryError(where + ": is open in " + std::to_string(loops.size()) +
                        " places; a part may have one open rim (the mouth), the others must "
                        "be closed");

  Vec3 centroid = Vec3::Zero();
  for (const Vec3& p : v) centroid += p;
  centroid /= static_cast<double>(v.size());

  // Group the triangles into planar faces; orient every plane away from the centroid.
  FacePlanes grouped(v, centroid, tol);
  grouped.reserve(t.size());
  std::vector<int> triangle_plane;
  triangle_plane.reserve(t.size());
  std::vector<int> corners(3);
  for (const auto& tri : t) {
    const Vec3 n = (v[tri[1]] - v[tri[0]]).cross(v[tri[2]] - v[tri[0]]);
    corners = {tri[0], tri[1], tri[2]};
    triangle_plane.push_back(grouped.add(n, corners));
  }
  int mouth_plane = -1;
  if (loops.size() == 1) {
    const auto& loop = loops[0];
    Vec3 n = Vec3::Zero();
    for (std::size_t i = 0; i < loop.size(); ++i) n += v[loop[i]].cross(v[loop[(i + 1) % loop.size()]]);
    if (!(n.norm() > 1e-12 * scale * scale))
      throw GeometryError(where + ": its open rim encloses no area");
    const Vec3 nu = n.normalized();
    for (int i : loop) {
      const double off = std::abs(nu.dot(v[i] - v[loop[0]]));
      if (off > tol)
        throw GeometryError(where + ": its open rim is not planar (a rim vertex is " + fmt(off) +
                            " cm off the rim's plane)");
    }
    const std::size_t before = grouped.planes().size();
    mouth_plane = grouped.add(n, loop);
    if (grouped.planes().size() == before)
      throw GeometryError(where + ": its open rim lies in the plane of one of its faces");
    part.mouth_loop = loop;
  }
  // Convexity: every vertex on the inner side of every face plane.
  const auto& planes = grouped.planes();
  if (const auto out = convexity_violation(v, planes, t, triangle_plane, tol))
    throw GeometryError(where + ": is not convex (a vertex lies " + fmt(*out) +
                        " cm outside the plane of one of its faces); split it into convex "
                        "objects (docs/geometry.md)");
  for (std::size_t k = 0; k < planes.size(); ++k) {
    part.faces.push_back(order_loop(v, planes[k].ids, planes[k].n));
    if (static_cast<int>(k) == mouth_plane) part.mouth_face = static_cast<int>(k);
  }
  if (part.mouth_face >= 0) part.mouth_loop = part.faces[part.mouth_face];
  return part;
}

// Separating-axis test: two convex parts overlap (more than touching) unless some face
// normal or edge cross product separates their projections.
bool overlap(const ConvexPolyhedron& a, const ConvexPolyhedron& b, double tol) {
  const auto separates = [&](const Vec3& ax) {
    return a.highest(ax) <= b.lowest(ax) + tol || b.highest(ax) <= a.lowest(ax) + tol;
  };
  // Face normals first: parts that touch face to face (a neck on a bulb) separate there.
  for (const auto& f : a.faces())
    if (separates(f.normal)) return false;
  for (const auto& f : b.faces())
    if (separates(f.normal)) return false;
  auto edges = [](const ConvexPolyhedron& p) {
    std::vector<Vec3> e;
    for (const auto& f : p.faces())
      for (int i = 0; i < f.count; ++i) {
        const Vec3 d = p.vertices()[p.loops()[f.first + (i + 1) % f.count]] -
                       p.vertices()[p.loops()[f.first + i]];
        if (d.norm() > 0) e.push_back(d.normalized());
      }
    return e;
  };
  const auto ea = edges(a), eb = edges(b);
  for (const Vec3& x : ea)
    for (const Vec3& y : eb) {
      const Vec3 c = x.cross(y);
      if (c.norm() > 1e-9 && separates(c.normalized())) return false;
    }
  return true;
}

}  // namespace

VesselParts obj_parts(const std::string& path, double wall) {
  // Read under the mesh cap (a FIFO or /dev/zero is refused, never read forever), checked
  // strictly, then parsed from memory with no material text: `mtllib` is never followed
  // (materials are unused), so it cannot name /dev/zero or a file outside the sandbox.
  std::string text;
  try {
    text = read_file(path, kMaxMeshFileBytes, "mesh");
  } catch (const InputError& e) {
    throw GeometryError(path + ": cannot read the OBJ file (" + e.what() + ")");
  }
  check_obj_text(text, path);
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, std::string(), config)) {
    std::string why = reader.Error();
    while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
    std::replace(why.begin(), why.end(), '\n', ' ');
    throw GeometryError(path + ": cannot read the OBJ file (" +
                        (why.empty() ? std::string("unknown error") : why) + ")");
  }
  const auto& xyz = reader.GetAttrib().vertices;
  std::vector<Vec3> global;
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
    const Vec3 p(xyz[i], xyz[i + 1], xyz[i + 2]);
    if (!p.allFinite())
      throw GeometryError(path + ": vertex " + std::to_string(i / 3 + 1) + " is not finite");
    global.push_back(p);
  }
  std::vector<RawPart> raw;
  for (const auto& shape : reader.GetShapes()) {
    const auto& idx = shape.mesh.indices;
    if (idx.empty()) continue;
    std::vector<std::array<int, 3>> tris;
    for (std::size_t i = 0; i + 2 < idx.size(); i += 3) {
      const std::array<int, 3> tri{idx[i].vertex_index, idx[i + 1].vertex_index, idx[i + 2].vertex_index};
      for (int k : tri)  // check_obj_text has made sure of it; a wrong index is never read
        if (k < 0 || static_cast<std::size_t>(k) >= global.size())
          throw GeometryError(path + ": a face refers to vertex " + std::to_string(k + 1) + " of " +
                              std::to_string(global.size()));
      tris.push_back(tri);
    }
    const std::string name = shape.name.empty() ? "object " + std::to_string(raw.size() + 1) : shape.name;
    raw.push_back(build_part(path, name, global, tris));
  }
  if (raw.empty()) throw GeometryError(path + ": has no faces");
  int open = -1;
  for (std::size_t i = 0; i < raw.size(); ++i)
    if (raw[i].mouth_face >= 0) {
      if (open >= 0)
        throw GeometryError(path + ": objects '" + raw[open].name + "' and '" + raw[i].name +
                            "' are both open; a vessel has one mouth");
      open = static_cast<int>(i);
    }
  if (open < 0)
    throw GeometryError(path + ": is closed everywhere; leave the mouth open (delete its face)");
  // C: the centre of the bounding box of all parts.
  Vec3 lo = raw[0].vertices[0], hi = lo;
  for (const auto& p : raw)
    for (const Vec3& x : p.vertices) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  const Vec3 c = 0.5 * (lo + hi);
  const double tol = 1e-6 * (hi - lo).norm();
  std::rotate(raw.begin() + open, raw.begin() + open + 1, raw.end());  // the open part last
  VesselParts out;
  out.describe = path;
  out.bottom = lo.y() - c.y();
  out.top = hi.y() - c.y();
  std::vector<const ConvexPolyhedron*> polys;
  for (auto& p : raw) {
    for (Vec3& x : p.vertices) x -= c;
    auto poly = std::make_unique<ConvexPolyhedron>(p.vertices, p.faces);
    if (!(poly->volume() > 0)) throw GeometryError(path + ": object '" + p.name + "' has no volume");
    if (p.mouth_face >= 0) {
      poly->set_open_face(p.mouth_face);
      std::vector<Vec3> loop;
      for (int i : p.mouth_loop) loop.push_back(p.vertices[i]);
      out.mouth = Mouth::polygon(std::move(loop));
    }
    polys.push_back(poly.get());
    out.cavity.push_back(std::move(poly));
  }
  for (std::size_t i = 0; i < polys.size(); ++i)
    for (std::size_t j = i + 1; j < polys.size(); ++j)
      if (overlap(*polys[i], *polys[j], tol))
        throw GeometryError(path + ": objects '" + raw[i].name + "' and '" + raw[j].name +
                            "' overlap; the parts of a composite vessel may only touch");
  if (wall > 0)
    add_mesh_walls(out, polys, static_cast<int>(polys.size()) - 1, raw.back().mouth_face, wall, path);
  return out;
}

}  // namespace pourlab::geometry
