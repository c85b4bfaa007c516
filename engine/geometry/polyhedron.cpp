// Exact plane cut of a convex polyhedron (see polyhedron.hpp for the method).
#include "geometry/polyhedron.hpp"

#include <algorithm>
#include <cmath>

namespace pourlab::geometry {

ConvexPolyhedron::ConvexPolyhedron(std::vector<Vec3> vertices,
                                   const std::vector<std::vector<int>>& faces)
    : vertices_(std::move(vertices)) {
  double size = 0;
  for (const Vec3& v : vertices_) size = std::max(size, v.cwiseAbs().maxCoeff());
  tolerance_ = 1e-12 * std::max(size, 1e-300);
  for (std::size_t input = 0; input < faces.size(); ++input) {
    const auto& loop = faces[input];
    // Newell's normal: robust for any planar loop, its length is twice the area.
    Vec3 n = Vec3::Zero();
    Vec3 centroid = Vec3::Zero();
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vec3& a = vertices_[loop[i]];
      const Vec3& b = vertices_[loop[(i + 1) % loop.size()]];
      n += a.cross(b);
      centroid += a;
    }
    centroid /= static_cast<double>(loop.size());
    const double len = n.norm();
    if (!(len > 0)) continue;  // a degenerate face bounds nothing
    Face f;
    f.normal = n / len;
    f.offset = f.normal.dot(centroid);
    f.first = static_cast<int>(loops_.size());
    f.count = static_cast<int>(loop.size());
    f.input = static_cast<int>(input);
    loops_.insert(loops_.end(), loop.begin(), loop.end());
    faces_.push_back(f);
    volume_ += f.offset * 0.5 * len / 3.0;  // pyramid from the origin
  }
}

ConvexPolyhedron ConvexPolyhedron::box(const Vec3& lo, const Vec3& hi) {
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i)
    v.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  // Vertex i has bit 0 = x, bit 1 = y, bit 2 = z. Loops counter-clockwise from outside.
  const std::vector<std::vector<int>> faces = {
      {0, 4, 6, 2},  // -x
      {1, 3, 7, 5},  // +x
      {0, 1, 5, 4},  // -y (bottom)
      {2, 6, 7, 3},  // +y (top)
      {0, 2, 3, 1},  // -z
      {4, 5, 7, 6},  // +z
  };
  return ConvexPolyhedron(std::move(v), faces);
}

Cut ConvexPolyhedron::cut(const Vec3& u, double H) const {
  // Reference point on the cutting plane, so the lid's pyramid has zero height: the lowest
  // vertex projected onto the plane. Near the bottom the liquid is a small body there, and a
  // nearby apex keeps its pyramids small instead of large and cancelling (a cube on its
  // vertex holding 1e-12 of its capacity is then still exact to ~1e-13).
  const Vec3* low = &vertices_[0];
  double low_h = u.dot(*low);
  for (const Vec3& v : vertices_) {
    const double h = u.dot(v);
    if (h < low_h) low_h = h, low = &v;
  }
  const Vec3 ref = *low + (H - low_h) * u;
  double six_volume = 0;
  // The clipped face runs ... exit -> entry ... along the plane; the lid (outward normal u)
  // runs the same segment backwards, so twice its area is u . sum(entry x exit).
  Vec3 lid = Vec3::Zero();
  for (const Face& f : faces_) {
    // Stream the face loop through a Sutherland-Hodgman clip against u.p < H and sum the
    // cross products of consecutive output points (relative to ref) without storing them.
    const int* idx = loops_.data() + f.first;
    Vec3 first_out, prev_out, exit_point, entry_point;
    bool have_out = false, have_exit = false, have_entry = false;
    Vec3 cross_sum = Vec3::Zero();
    auto emit = [&](const Vec3& p) {
      if (have_out) cross_sum += prev_out.cross(p);
      else first_out = p, have_out = true;
      prev_out = p;
    };
    Vec3 a = vertices_[idx[f.count - 1]] - ref;
    double ha = u.dot(a);
    for (int i = 0; i < f.count; ++i) {
      const Vec3 b = vertices_[idx[i]] - ref;
      const double hb = u.dot(b);
      // Inside means strictly below the plane: a face lying in the plane is then outside,
      // and the lid area at a level equal to a face's height is the limit from below.
      if (ha < 0) {
        if (hb < 0) {
          emit(b);
        } else {
          const double t = ha / (ha - hb);  // ha < 0 <= hb: denominator < 0, t in (0, 1]
          exit_point = a + t * (b - a);
          have_exit = true;
          emit(exit_point);
        }
      } else if (hb < 0) {
        const double t = ha / (ha - hb);  // ha >= 0 > hb: t in [0, 1)
        entry_point = a + t * (b - a);
        have_entry = true;
        emit(entry_point);
        emit(b);
      }
      a = b;
      ha = hb;
    }
    if (!have_out) continue;
    cross_sum += prev_out.cross(first_out);
    // Pyramid of apex ref over the clipped face: height (offset - n.ref), area n.S / 2.
    six_volume += (f.offset - f.normal.dot(ref)) * f.normal.dot(cross_sum);
    if (have_exit && have_entry) lid += entry_point.cross(exit_point);
  }
  Cut c;
  c.volume = std::clamp(six_volume / 6.0, 0.0, volume_);
  c.area = std::max(0.0, 0.5 * u.dot(lid));
  return c;
}

double ConvexPolyhedron::lowest(const Vec3& u) const {
  double m = u.dot(vertices_[0]);
  for (const Vec3& v : vertices_) m = std::min(m, u.dot(v));
  return m;
}

double ConvexPolyhedron::highest(const Vec3& u) const {
  double m = u.dot(vertices_[0]);
  for (const Vec3& v : vertices_) m = std::max(m, u.dot(v));
  return m;
}

bool ConvexPolyhedron::contains(const Vec3& p) const {
  for (const Face& f : faces_)
    if (f.normal.dot(p) - f.offset > tolerance_) return false;
  return true;
}

double ConvexPolyhedron::reach() const {
  double r = 0;
  for (const Vec3& v : vertices_) r = std::max(r, v.norm());
  return r;
}

void ConvexPolyhedron::append_mesh(Mesh& mesh, bool open) const {
  const int base = static_cast<int>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), vertices_.begin(), vertices_.end());
  for (const Face& f : faces_) {
    if (open && f.input == open_face_) continue;
    const int* idx = loops_.data() + f.first;
    for (int i = 1; i + 1 < f.count; ++i)
      mesh.triangles.push_back({base + idx[0], base + idx[i], base + idx[i + 1]});
  }
}

}  // namespace pourlab::geometry
