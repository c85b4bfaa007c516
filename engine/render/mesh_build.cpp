// CPU geometry for a frame (mesh_build.hpp).
#include "render/mesh_build.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace pourlab::render {

namespace {

using Vec3 = Eigen::Vector3d;

void push(Triangles& out, const Vec3& p, const Vec3& n) {
  out.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                 static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())});
}

void push_triangle(Triangles& out, const Vec3& a, const Vec3& b, const Vec3& c) {
  Vec3 n = (b - a).cross(c - a);
  const double len = n.norm();
  if (!(len > 1e-12)) return;  // degenerate: nothing to see, and no NaN normal
  n /= len;
  push(out, a, n);
  push(out, b, n);
  push(out, c, n);
}

std::vector<Vec3> posed_vertices(const geometry::Mesh& mesh, const geometry::Pose& pose) {
  const geometry::Mat3 r = geometry::rotation(pose.orientation);
  std::vector<Vec3> w;
  w.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) w.push_back(r * v + pose.position);
  return w;
}

// Clips one triangle (a, b, c) to the half-space d <= 0 where d = signed distance; returns
// the kept polygon (0, 3 or 4 vertices) and, when the plane cuts it, the cut segment.
struct Clip {
  std::vector<Vec3> kept;
  bool cut = false;
  Segment segment;
};

Clip clip_triangle(const std::array<Vec3, 3>& p, const std::array<double, 3>& d) {
  Clip out;
  std::vector<Vec3> cut_points;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (d[i] <= 0) out.kept.push_back(p[i]);
    if ((d[i] < 0 && d[j] > 0) || (d[i] > 0 && d[j] < 0)) {
      // The edge crosses the plane where the interpolated distance is zero.
      const double t = d[i] / (d[i] - d[j]);
      const Vec3 x = p[i] + t * (p[j] - p[i]);
      out.kept.push_back(x);
      cut_points.push_back(x);
    } else if (d[i] == 0 && d[j] > 0) {
      cut_points.push_back(p[i]);
    } else if (d[j] == 0 && d[i] > 0) {
      cut_points.push_back(p[j]);
    }
  }
  if (cut_points.size() == 2) {
    out.cut = true;
    out.segment = {cut_points[0], cut_points[1]};
  }
  return out;
}

std::vector<Segment> slice(const std::vector<Vec3>& pts, const geometry::Mesh& mesh,
                           const std::vector<double>& d) {
  std::vector<Segment> segs;
  for (const auto& t : mesh.triangles) {
    const auto c = clip_triangle({pts[t[0]], pts[t[1]], pts[t[2]]}, {d[t[0]], d[t[1]], d[t[2]]});
    if (c.cut) segs.push_back(c.segment);
  }
  return segs;
}

}  // namespace

void add_posed_mesh(const geometry::Mesh& mesh, const geometry::Pose& pose, Triangles& out) {
  const auto w = posed_vertices(mesh, pose);
  for (const auto& t : mesh.triangles) push_triangle(out, w[t[0]], w[t[1]], w[t[2]]);
}

namespace {

/// The segments fanned from c, each triangle wound counter-clockwise seen from along n
/// (whatever the segment's order) and facing n.
void add_fan(const std::vector<Segment>& segments, const Vec3& c, const Vec3& n, Triangles& out) {
  for (const auto& s : segments) {
    const bool ccw = (s[0] - c).cross(s[1] - c).dot(n) > 0;
    const Vec3& a = ccw ? s[0] : s[1];
    const Vec3& b = ccw ? s[1] : s[0];
    if ((a - c).cross(b - c).norm() < 1e-12) continue;
    push(out, c, n);
    push(out, a, n);
    push(out, b, n);
  }
}

Vec3 centroid(const std::vector<Segment>& segments) {
  Vec3 c = Vec3::Zero();
  for (const auto& s : segments) c += s[0] + s[1];
  return c / (2.0 * static_cast<double>(segments.size()));
}

}  // namespace

void add_section(const std::vector<Segment>& segments, double y, Triangles& out) {
  if (segments.empty()) return;
  Vec3 c = centroid(segments);
  c.y() = y;
  add_fan(segments, c, Vec3::UnitY(), out);
}

void add_clipped_below_plane(const geometry::Mesh& mesh, const geometry::Pose& pose, const Vec3& point,
                             const Vec3& normal, Triangles& body, Triangles& cap) {
  const auto w = posed_vertices(mesh, pose);
  std::vector<Segment> segs;
  for (const auto& t : mesh.triangles) {
    const std::array<Vec3, 3> p{w[t[0]], w[t[1]], w[t[2]]};
    const auto c = clip_triangle(p, {normal.dot(p[0] - point), normal.dot(p[1] - point), normal.dot(p[2] - point)});
    for (std::size_t i = 1; i + 1 < c.kept.size(); ++i) push_triangle(body, c.kept[0], c.kept[i], c.kept[i + 1]);
    if (c.cut) segs.push_back(c.segment);
  }
  if (segs.empty()) return;
  // The cap: the cut's segments fanned from their centroid, on the plane, facing along normal.
  Vec3 c = centroid(segs);
  c -= normal.dot(c - point) * normal;
  add_fan(segs, c, normal, cap);
}

void add_clipped_below(const geometry::Mesh& mesh, const geometry::Pose& pose, double level,
                       Triangles& body, Triangles& cap) {
  const auto w = posed_vertices(mesh, pose);
  std::vector<Segment> segs;
  for (const auto& t : mesh.triangles) {
    const std::array<Vec3, 3> p{w[t[0]], w[t[1]], w[t[2]]};
    const auto c = clip_triangle(p, {p[0].y() - level, p[1].y() - level, p[2].y() - level});
    for (std::size_t i = 1; i + 1 < c.kept.size(); ++i) {
      push_triangle(body, c.kept[0], c.kept[i], c.kept[i + 1]);
    }
    if (c.cut) segs.push_back(c.segment);
  }
  add_section(segs, level, cap);
}

std::vector<Segment> slice_world(const geometry::Mesh& mesh, const geometry::Pose& pose,
                                 double level) {
  const auto w = posed_vertices(mesh, pose);
  std::vector<double> d;
  d.reserve(w.size());
  for (const auto& p : w) d.push_back(p.y() - level);
  return slice(w, mesh, d);
}

std::vector<Segment> slice_vessel(const geometry::Mesh& mesh, const geometry::Pose& pose,
                                  double height) {
  const auto w = posed_vertices(mesh, pose);
  std::vector<double> d;
  d.reserve(w.size());
  for (const auto& v : mesh.vertices) d.push_back(v.y() - height);
  return slice(w, mesh, d);
}

void add_tube(const Vec3& a, const Vec3& b, double radius, Triangles& out) {
  const Vec3 axis = b - a;
  const double len = axis.norm();
  if (!(len > 1e-9)) return;
  const Vec3 t = axis / len;
  const Vec3 helper = std::abs(t.y()) < 0.9 ? Vec3::UnitY() : Vec3::UnitX();
  const Vec3 u = t.cross(helper).normalized() * radius;
  const Vec3 v = t.cross(u).normalized() * radius;
  // Extend each end by the radius so consecutive pieces of a polyline overlap at joints.
  const Vec3 a0 = a - t * radius, b0 = b + t * radius;
  const std::array<Vec3, 4> ring{u + v, -u + v, -u - v, u - v};
  for (int i = 0; i < 4; ++i) {
    const Vec3& p = ring[i];
    const Vec3& q = ring[(i + 1) % 4];
    push_triangle(out, a0 + p, b0 + p, b0 + q);
    push_triangle(out, a0 + p, b0 + q, a0 + q);
  }
  // End caps, so a short piece seen end-on is not hollow.
  push_triangle(out, a0 + ring[0], a0 + ring[2], a0 + ring[1]);
  push_triangle(out, a0 + ring[0], a0 + ring[3], a0 + ring[2]);
  push_triangle(out, b0 + ring[0], b0 + ring[1], b0 + ring[2]);
  push_triangle(out, b0 + ring[0], b0 + ring[2], b0 + ring[3]);
}

void add_box(const Vec3& lo, const Vec3& hi, Triangles& out) {
  // The eight corners, index bit 0 = x, 1 = y, 2 = z at hi; each face wound outwards.
  auto c = [&](int i) {
    return Vec3((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  };
  constexpr int faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                               {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& f : faces) {
    push_triangle(out, c(f[0]), c(f[1]), c(f[2]));
    push_triangle(out, c(f[0]), c(f[2]), c(f[3]));
  }
}

void add_cylinder(const Vec3& a, const Vec3& b, double radius, int segments, Triangles& out) {
  const Vec3 axis = b - a;
  const double len = axis.norm();
  if (!(len > 1e-9) || segments < 3) return;
  const Vec3 t = axis / len;
  const Vec3 helper = std::abs(t.y()) < 0.9 ? Vec3::UnitY() : Vec3::UnitX();
  const Vec3 u = t.cross(helper).normalized();
  const Vec3 v = t.cross(u);
  auto dir = [&](int k) {
    const double phi = 2.0 * std::numbers::pi * k / segments;
    return Vec3(std::cos(phi) * u + std::sin(phi) * v);
  };
  for (int k = 0; k < segments; ++k) {
    const Vec3 n0 = dir(k), n1 = dir(k + 1);
    const Vec3 p0 = a + n0 * radius, p1 = a + n1 * radius, q0 = b + n0 * radius, q1 = b + n1 * radius;
    // Smooth side: each vertex's normal is its own radial direction.
    push(out, p0, n0);
    push(out, q0, n0);
    push(out, q1, n1);
    push(out, p0, n0);
    push(out, q1, n1);
    push(out, p1, n1);
    push_triangle(out, a, p1, p0);
    push_triangle(out, b, q0, q1);
  }
}

void add_ribbon(const Vec3& a, const Vec3& b, double radius, const Vec3& eye,
                const std::function<double(const Vec3&)>& pad, Triangles& out) {
  const Vec3 axis = b - a;
  const double len = axis.norm();
  if (!(len > 1e-9) || !(radius > 0)) return;
  const Vec3 t = axis / len;
  Vec3 side = t.cross(eye - 0.5 * (a + b));
  if (!(side.norm() > 1e-9)) return;  // seen end-on: nothing of it shows
  side.normalize();
  const Vec3 a0 = a - t * radius, b0 = b + t * radius;
  const double ra = radius + pad(a0), rb = radius + pad(b0);
  auto put = [&](const Vec3& centre, double half, double sign) {
    push(out, centre + side * (sign * half), side * (sign * half / radius));
  };
  put(a0, ra, -1);
  put(b0, rb, -1);
  put(b0, rb, 1);
  put(a0, ra, -1);
  put(b0, rb, 1);
  put(a0, ra, 1);
}

std::vector<Vec3> posed_points(const std::vector<Vec3>& points, const geometry::Pose& pose) {
  const geometry::Mat3 r = geometry::rotation(pose.orientation);
  std::vector<Vec3> w;
  w.reserve(points.size());
  for (const auto& p : points) w.push_back(r * p + pose.position);
  return w;
}

}  // namespace pourlab::render
