// Halfspace intersection by clipping (see halfspace.hpp): start from a box that holds the
// body, cut it by each plane in turn -- every face polygon is clipped (Sutherland-Hodgman)
// and the points on the plane close the cut as a new face -- then weld the points into
// shared vertices. O(planes x size of the body): load time only.
#include "geometry/halfspace.hpp"

#include <algorithm>
#include <cmath>

namespace pourlab::geometry {
namespace {

struct Polygon {
  std::vector<Vec3> points;  // counter-clockwise seen from outside
  int plane;                 // -1: still a face of the starting box
};

// Twice the area vector of a loop (Newell).
Vec3 area2(const std::vector<Vec3>& loop) {
  Vec3 n = Vec3::Zero();
  for (std::size_t i = 0; i < loop.size(); ++i) n += loop[i].cross(loop[(i + 1) % loop.size()]);
  return n;
}

std::vector<Polygon> start_box(double h) {
  std::vector<Vec3> c;
  for (int i = 0; i < 8; ++i) c.emplace_back(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h);
  // Vertex i has bit 0 = x, bit 1 = y, bit 2 = z; loops counter-clockwise from outside.
  const int loops[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  std::vector<Polygon> faces;
  for (const auto& l : loops) faces.push_back({{c[l[0]], c[l[1]], c[l[2]], c[l[3]]}, -1});
  return faces;
}

// The points of a cut, ordered counter-clockwise about n, near-duplicates dropped.
std::vector<Vec3> order_cap(std::vector<Vec3> pts, const Vec3& n, double weld) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : pts) c += p;
  c /= static_cast<double>(pts.size());
  const Vec3 e1 = n.unitOrthogonal();
  const Vec3 e2 = n.cross(e1);
  std::sort(pts.begin(), pts.end(), [&](const Vec3& a, const Vec3& b) {
    return std::atan2((a - c).dot(e2), (a - c).dot(e1)) < std::atan2((b - c).dot(e2), (b - c).dot(e1));
  });
  std::vector<Vec3> out;
  for (const Vec3& p : pts)
    if (out.empty() || (p - out.back()).norm() > weld) out.push_back(p);
  while (out.size() > 1 && (out.front() - out.back()).norm() <= weld) out.pop_back();
  return out;
}

}  // namespace

PolyhedronLoops intersect_halfspaces(const std::vector<HalfSpace>& planes, double size) {
  const double on = 1e-12 * size;   // a point this close to a plane is on it
  const double weld = 1e-9 * size;  // points this close are one vertex
  std::vector<Polygon> faces = start_box(2 * size);
  for (std::size_t i = 0; i < planes.size() && !faces.empty(); ++i) {
    const HalfSpace& h = planes[i];
    std::vector<Polygon> kept;
    std::vector<Vec3> cap;
    bool cuts = false;  // some point strictly outside: else the plane adds no face (it is
                        // redundant, or the plane of a face already there)
    for (const Polygon& f : faces) {
      Polygon out{{}, f.plane};
      const std::size_t n = f.points.size();
      Vec3 a = f.points[n - 1];
      double da = h.n.dot(a) - h.d;
      for (std::size_t k = 0; k < n; ++k) {
        const Vec3& b = f.points[k];
        const double db = h.n.dot(b) - h.d;
        const bool a_in = da <= on, b_in = db <= on;
        cuts = cuts || !b_in;
        // A crossing strictly between the ends: da and db lie on either side of +-on.
        if (a_in != b_in && (a_in ? da < -on : db < -on)) {
          const Vec3 p = a + (da / (da - db)) * (b - a);
          out.points.push_back(p);
          cap.push_back(p);
        }
        if (b_in) {
          out.points.push_back(b);
          if (db >= -on) cap.push_back(b);
        }
        a = b;
        da = db;
      }
      if (out.points.size() >= 3 && area2(out.points).norm() > weld * weld) kept.push_back(std::move(out));
    }
    if (cuts && cap.size() >= 3) {
      std::vector<Vec3> loop = order_cap(std::move(cap), h.n, weld);
      if (loop.size() >= 3 && area2(loop).norm() > weld * weld)
        kept.push_back({std::move(loop), static_cast<int>(i)});
    }
    faces = std::move(kept);
  }
  PolyhedronLoops out;
  // Fewer than four faces bound no volume: the planes leave no interior.
  if (faces.size() < 4) return out;
  for (const Polygon& f : faces) {
    if (f.plane < 0)
      throw GeometryError("halfspace intersection: the planes do not enclose a bounded body");
    std::vector<int> loop;
    for (const Vec3& p : f.points) {
      int id = -1;
      for (std::size_t v = 0; v < out.vertices.size() && id < 0; ++v)
        if ((out.vertices[v] - p).norm() <= weld) id = static_cast<int>(v);
      if (id < 0) {
        id = static_cast<int>(out.vertices.size());
        out.vertices.push_back(p);
      }
      if (loop.empty() || loop.back() != id) loop.push_back(id);
    }
    while (loop.size() > 1 && loop.front() == loop.back()) loop.pop_back();
    if (loop.size() < 3) continue;
    out.faces.push_back(std::move(loop));
    out.plane.push_back(f.plane);
  }
  return out;
}

}  // namespace pourlab::geometry
