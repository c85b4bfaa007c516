// Exact plane cut of a convex polyhedron (see polyhedron.hpp for the method).
#include "geometry/polyhedron.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "geometry/level_solver.hpp"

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
    f.area2 = len;
    // The face's 2-D frame: e1 along its first edge, e2 = n x e1, so a loop
    // counter-clockwise about n is counter-clockwise in (e1, e2) and its shoelace positive.
    Vec3 e1 = vertices_[loop[1 % loop.size()]] - vertices_[loop[0]];
    e1 -= f.normal.dot(e1) * f.normal;
    e1 = e1.norm() > 0 ? e1.normalized() : f.normal.unitOrthogonal();
    const Vec3 e2 = f.normal.cross(e1);
    for (int i : loop) {
      loop_xy_.push_back(e1.dot(vertices_[i]));
      loop_xy_.push_back(e2.dot(vertices_[i]));
    }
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

int ConvexPolyhedron::lowest_vertex(const Vec3& u) const {
  int low = 0;
  double low_h = u.dot(vertices_[0]);
  for (std::size_t i = 1; i < vertices_.size(); ++i) {
    const double h = u.dot(vertices_[i]);
    if (h < low_h) low_h = h, low = static_cast<int>(i);
  }
  return low;
}

int ConvexPolyhedron::fill_heights(const Vec3& u, double* h) const {
  // Four running minima: one would make every comparison wait for the one before.
  const std::size_t n = vertices_.size();
  const double inf = std::numeric_limits<double>::infinity();
  double m[4] = {inf, inf, inf, inf};
  for (std::size_t i = 0; i < n; ++i) {
    h[i] = u.dot(vertices_[i]);
    m[i & 3] = std::min(m[i & 3], h[i]);
  }
  const double lowest = std::min(std::min(m[0], m[1]), std::min(m[2], m[3]));
  for (std::size_t i = 0; i < n; ++i)
    if (h[i] == lowest) return static_cast<int>(i);
  return 0;  // unreachable: some height is the lowest
}

template <class Height>
Cut ConvexPolyhedron::cut_heights(const Vec3& u, double H, const Height& height, int low) const {
  // Reference point on the cutting plane, so the lid's pyramid has zero height: the lowest
  // vertex projected onto the plane. Near the bottom the liquid is a small body there, and a
  // nearby apex keeps its pyramids small instead of large and cancelling (a cube on its
  // vertex holding 1e-12 of its capacity is then still exact to ~1e-13).
  const Vec3& apex = vertices_[low];
  const Vec3 ref = apex + ((H - height(low)) / u.squaredNorm()) * u;
  // Inside means strictly below the plane: a face lying in the plane is then outside, and
  // the area at a level equal to a face's height is the limit from below.
  auto inside = [](double h) { return h < 0; };
  double six_volume = 0, lid_area2 = 0;
  for (const Face& f : faces_) {
    const int* idx = loops_.data() + f.first;
    int in = 0;
    for (int i = 0; i < f.count; ++i) in += inside(height(idx[i]) - H);
    if (in == 0) continue;
    double area2 = f.area2;
    if (in < f.count) {
      // Stream the loop through a Sutherland-Hodgman clip against the half-space below the
      // plane, in the face's 2-D frame, summing the shoelace of the output points relative
      // to the first of them, without storing them.
      const double* xy = loop_xy_.data() + 2 * f.first;
      double x0 = 0, y0 = 0, px = 0, py = 0, sum = 0;
      bool have = false;
      auto emit = [&](double x, double y) {
        if (!have) {
          x0 = x, y0 = y, have = true;
          return;
        }
        const double qx = x - x0, qy = y - y0;
        sum += px * qy - py * qx;
        px = qx, py = qy;
      };
      double ax = xy[2 * (f.count - 1)], ay = xy[2 * (f.count - 1) + 1];
      double ha = height(idx[f.count - 1]) - H;
      bool a_in = inside(ha);
      for (int i = 0; i < f.count; ++i) {
        const double bx = xy[2 * i], by = xy[2 * i + 1];
        const double hb = height(idx[i]) - H;
        const bool b_in = inside(hb);
        if (a_in != b_in) {
          // One end in, one out: ha and hb differ in sign (or one is 0 on the outside), so
          // ha - hb != 0 and t lies in [0, 1].
          const double t = ha / (ha - hb);
          emit(ax + t * (bx - ax), ay + t * (by - ay));
        }
        if (b_in) emit(bx, by);
        ax = bx, ay = by, ha = hb, a_in = b_in;
      }
      area2 = sum;
    }
    // Pyramid of apex ref over the clipped face: height (offset - n.ref), area area2 / 2.
    six_volume += (f.offset - f.normal.dot(ref)) * area2;
    lid_area2 -= u.dot(f.normal) * area2;
  }
  Cut c;
  c.volume = std::clamp(six_volume / 6.0, 0.0, volume_);
  c.area = std::max(0.0, 0.5 * lid_area2);
  return c;
}

Cut ConvexPolyhedron::cut(const Vec3& u, double H) const {
  if (vertices_.size() <= kStackVertices) {
    std::array<double, kStackVertices> h;  // left uninitialised: every entry is written
    const int low = fill_heights(u, h.data());
    return cut_heights(u, H, [&](int i) { return h[i]; }, low);
  }
  return cut_heights(u, H, [&](int i) { return u.dot(vertices_[i]); }, lowest_vertex(u));
}

double ConvexPolyhedron::solve_level(const Vec3& u, double target, double lo, double hi,
                                     double v_hi, double a_hi) const {
  // Heights once per query, reused by every cut of the solve. The slope at lo is taken
  // from above (a level bottom's full area, not the 0 below it), so that the cubic through
  // the ends of a piece that starts at the bottom is exact (an upright box or cup).
  auto solve = [&](const auto& height, int low) {
    auto f = [&](double H) { return cut_heights(u, H, height, low); };
    // Only faces lying in the plane at lo (all corners at the lowest height) have area there.
    double a_lo = 0;
    for (const Face& face : faces_) {
      const int* idx = loops_.data() + face.first;
      bool level = true;
      for (int i = 0; i < face.count && level; ++i) level = height(idx[i]) <= lo;
      if (level) a_lo -= 0.5 * u.dot(face.normal) * face.area2;
    }
    a_lo = std::max(0.0, a_lo);
    // V is one cubic between consecutive vertex heights (docs/model.md section 5).
    struct Pieces {
      const ConvexPolyhedron& p;
      const decltype(height)& h_of;
      bool known() const { return true; }
      double vertex_between(double a, double b) const {
        const double lo = std::min(a, b), hi = std::max(a, b);
        double best = std::numeric_limits<double>::quiet_NaN(), dist = hi - lo;
        for (std::size_t i = 0; i < p.vertices_.size(); ++i) {
          const double h = h_of(static_cast<int>(i));
          if (h > lo && h < hi && std::abs(h - a) < dist) best = h, dist = std::abs(h - a);
        }
        return best;
      }
    };
    return pourlab::geometry::solve_level(f, target, LevelEnd{lo, 0, a_lo}, LevelEnd{hi, v_hi, a_hi},
                                          Pieces{*this, height});
  };
  if (vertices_.size() <= kStackVertices) {
    std::array<double, kStackVertices> h;  // left uninitialised: every entry is written
    return solve([&](int i) { return h[i]; }, fill_heights(u, h.data()));
  }
  return solve([&](int i) { return u.dot(vertices_[i]); }, lowest_vertex(u));
}

bool ConvexPolyhedron::lid_moment(const Vec3& u, double H, Vec3& moment) const {
  // The lid is the polygon of the plane's crossings of the faces: each crossed face gives
  // one edge, from where its loop comes back below the plane (entry) to where it leaves
  // (exit), and the lid runs them backwards. Triangles from a point on the plane to these
  // edges: area (u . (e - r) x (x - r)) / 2, centroid (r + e + x) / 3. Build time only.
  const Vec3 ref = vertices_[lowest_vertex(u)];
  const Vec3 r = ref + ((H - u.dot(ref)) / u.squaredNorm()) * u;
  moment = Vec3::Zero();
  for (const Face& f : faces_) {
    const int* idx = loops_.data() + f.first;
    Vec3 entry = Vec3::Zero(), exit = Vec3::Zero();  // set below before use (have_entry, have_exit)
    bool have_entry = false, have_exit = false;
    Vec3 a = vertices_[idx[f.count - 1]];
    double ha = u.dot(a) - H;
    for (int i = 0; i < f.count; ++i) {
      const Vec3& b = vertices_[idx[i]];
      const double hb = u.dot(b) - H;
      if ((ha < 0) != (hb < 0)) {
        const Vec3 p = a + (ha / (ha - hb)) * (b - a);
        if (ha < 0) exit = p, have_exit = true;
        else entry = p, have_entry = true;
      }
      a = b;
      ha = hb;
    }
    if (!have_entry || !have_exit) continue;
    const double area = 0.5 * u.dot((entry - r).cross(exit - r));
    moment += area * (r + entry + exit) / 3.0;
  }
  return true;
}

double ConvexPolyhedron::lowest(const Vec3& u) const {
  // Four running minima, so that the comparisons do not wait for each other.
  double m[4];
  std::fill(m, m + 4, u.dot(vertices_[0]));
  for (std::size_t i = 0; i < vertices_.size(); ++i) m[i & 3] = std::min(m[i & 3], u.dot(vertices_[i]));
  return std::min(std::min(m[0], m[1]), std::min(m[2], m[3]));
}

double ConvexPolyhedron::highest(const Vec3& u) const {
  return -lowest(-u);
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
