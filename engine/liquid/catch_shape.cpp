// Derived catch geometry of a vessel: mouth plane and polygon, outer triangles.
#include "liquid/catch_shape.hpp"

#include <algorithm>
#include <cmath>

namespace pourlab::liquid {

bool CatchShape::in_mouth(const Vec3& p) const {
  const Vec3 d = p - mouth_centre;
  const double u = d.dot(mouth_u), w = d.dot(mouth_w);
  const double r2 = u * u + w * w;
  if (r2 <= mouth_inner2) return true;
  if (r2 > mouth_outer2) return false;
  // Crossing number: works for any simple polygon, convex or not.
  bool inside = false;
  const std::size_t n = mouth_polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const auto& a = mouth_polygon[i];
    const auto& b = mouth_polygon[j];
    if ((a[1] > w) != (b[1] > w)) {
      const double x = a[0] + (w - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
      if (u < x) inside = !inside;
    }
  }
  return inside;
}

bool CatchShape::first_hit(const Vec3& q0, const Vec3& q1, double& t_out, Vec3& normal) const {
  // Reject by the box first: most candidates that reach here miss the body entirely.
  const Vec3 lo = q0.cwiseMin(q1), hi = q0.cwiseMax(q1);
  if ((hi.array() < outer_min.array()).any() || (lo.array() > outer_max.array()).any()) return false;
  const Vec3 dir = q1 - q0;
  bool hit = false;
  double best = 2.0;
  // Moller-Trumbore, two-sided: a particle can meet a face from either side only from
  // outside (inside the cavity it is caught first), so the side does not matter; the normal
  // is flipped to face the particle.
  for (std::size_t g = 0; g < group_box.size(); ++g) {
    if ((hi.array() < group_box[g][0].array()).any() || (lo.array() > group_box[g][1].array()).any()) continue;
    const std::size_t end = std::min(outer.size(), (g + 1) * kGroup);
    for (std::size_t ti = g * kGroup; ti < end; ++ti) {
      const CatchTriangle& tri = outer[ti];
      const Vec3 p = dir.cross(tri.e2);
      const double det = tri.e1.dot(p);
      if (std::abs(det) < 1e-14) continue;
      const double inv = 1.0 / det;
      const Vec3 s = q0 - tri.a;
      const double u = s.dot(p) * inv;
      if (u < 0.0 || u > 1.0) continue;
      const Vec3 q = s.cross(tri.e1);
      const double v = dir.dot(q) * inv;
      if (v < 0.0 || u + v > 1.0) continue;
      const double t = tri.e2.dot(q) * inv;
      if (t < 0.0 || t > 1.0 || t >= best) continue;
      if (tri.lid && in_mouth(q0 + t * dir)) continue;  // through the open mouth
      best = t;
      normal = tri.normal.dot(dir) > 0.0 ? Vec3(-tri.normal) : tri.normal;
      hit = true;
    }
  }
  if (hit) t_out = best;
  return hit;
}

std::shared_ptr<const CatchShape> make_catch_shape(const geometry::Shape& shape) {
  auto cs = std::make_shared<CatchShape>();
  cs->radius = shape.radius();
  const auto& rim = shape.rim();
  // Newell's method gives the plane normal of a polygon robustly; counter-clockwise seen
  // from +y means it points up, out of the cavity, for an upright vessel.
  Vec3 n = Vec3::Zero(), c = Vec3::Zero();
  for (std::size_t i = 0; i < rim.size(); ++i) {
    const Vec3& a = rim[i];
    const Vec3& b = rim[(i + 1) % rim.size()];
    n.x() += (a.y() - b.y()) * (a.z() + b.z());
    n.y() += (a.z() - b.z()) * (a.x() + b.x());
    n.z() += (a.x() - b.x()) * (a.y() + b.y());
    c += a;
  }
  if (!rim.empty()) c /= static_cast<double>(rim.size());
  if (n.norm() < 1e-12) n = Vec3::UnitY();
  n.normalize();
  // The mouth faces away from the cavity: if the cavity's lowest point (upright) is on the
  // normal's side, the rim was listed the other way round; flip.
  const Vec3 bottom(0.0, shape.lowest(geometry::Orientation{}), 0.0);
  if (n.dot(bottom - c) > 0.0) n = -n;
  cs->mouth_centre = c;
  cs->mouth_normal = n;
  const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitZ();
  cs->mouth_u = n.cross(helper).normalized();
  cs->mouth_w = n.cross(cs->mouth_u);
  for (const Vec3& p : rim) {
    const Vec3 d = p - c;
    cs->mouth_polygon.push_back({d.dot(cs->mouth_u), d.dot(cs->mouth_w)});
  }

  // The inner disc: the distance from the centre to the nearest edge line (exact for a
  // convex polygon, and only used to accept, so a concave one just gets 0 when unsure).
  double inner = 1e300, outer = 0;
  const auto& poly = cs->mouth_polygon;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % poly.size()];
    outer = std::max(outer, a[0] * a[0] + a[1] * a[1]);
    const double ex = b[0] - a[0], ey = b[1] - a[1];
    const double len = std::sqrt(ex * ex + ey * ey);
    if (len > 0) inner = std::min(inner, std::abs(a[0] * ey - a[1] * ex) / len);
  }
  bool convex = poly.size() >= 3;
  for (std::size_t i = 0; convex && i < poly.size(); ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % poly.size()];
    const auto& next = poly[(i + 2) % poly.size()];
    const double cross = (b[0] - a[0]) * (next[1] - b[1]) - (b[1] - a[1]) * (next[0] - b[0]);
    const double first = (poly[1][0] - poly[0][0]) * (poly[2][1] - poly[1][1]) -
                         (poly[1][1] - poly[0][1]) * (poly[2][0] - poly[1][0]);
    if (cross * first < 0) convex = false;
  }
  cs->mouth_inner2 = convex ? inner * inner * (1.0 - 1e-12) : 0.0;
  cs->mouth_outer2 = outer * (1.0 + 1e-12);
  const geometry::Mesh& mesh = shape.outer_mesh().triangles.empty() ? shape.cavity_mesh()
                                                                    : shape.outer_mesh();
  cs->outer_min = Vec3::Constant(1e300);
  cs->outer_max = Vec3::Constant(-1e300);
  for (const Vec3& v : mesh.vertices) {
    cs->outer_min = cs->outer_min.cwiseMin(v);
    cs->outer_max = cs->outer_max.cwiseMax(v);
  }
  if (mesh.vertices.empty()) {
    cs->outer_min = Vec3::Constant(-cs->radius);
    cs->outer_max = Vec3::Constant(cs->radius);
  }
  // The axis reach: the farthest vertex of the mesh or the rim from the y axis, plus the
  // pad (mesh vertices lie on the analytic surface; its faces and the analytic body stray
  // from their extent by less than the pad, which the broad phase's box relies on too).
  cs->pad = 0.01 + 1e-3 * cs->radius;
  double axis_r2 = 0;
  for (const Vec3& v : mesh.vertices) axis_r2 = std::max(axis_r2, v.x() * v.x() + v.z() * v.z());
  for (const Vec3& v : rim) axis_r2 = std::max(axis_r2, v.x() * v.x() + v.z() * v.z());
  if (mesh.vertices.empty()) axis_r2 = cs->radius * cs->radius;
  const double reach = std::sqrt(axis_r2) + cs->pad;
  cs->axis_reach2 = reach * reach;
  const double eps = 1e-6 * std::max(1.0, cs->radius);
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Vec3& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Vec3& d = mesh.vertices[static_cast<std::size_t>(t[2])];
    // A closed outer mesh has a lid over the mouth, which must not stop particles entering,
    // but a lid triangle (a fan from the centre, say) also covers the rim's top between the
    // mouth and the outer edge, which must: so lid triangles stay, and first_hit ignores a
    // hit on one inside the mouth. (Dropping them let liquid that landed on a thick rim
    // fall into the wall and be put back, step after step: it never left.)
    const bool in_plane = std::abs((a - c).dot(n)) < eps && std::abs((b - c).dot(n)) < eps &&
                          std::abs((d - c).dot(n)) < eps;
    CatchTriangle tri{a, b - a, d - a, (b - a).cross(d - a), in_plane};
    const double len = tri.normal.norm();
    if (len < 1e-14) continue;
    tri.normal /= len;
    cs->outer.push_back(tri);
  }
  double max_s = -1e300;
  for (const Vec3& v : mesh.vertices) max_s = std::max(max_s, (v - c).dot(n));
  cs->below_mouth = !mesh.vertices.empty() && max_s <= CatchShape::kPlaneTol;
  for (std::size_t start = 0; start < cs->outer.size(); start += CatchShape::kGroup) {
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    const std::size_t end = std::min(cs->outer.size(), start + CatchShape::kGroup);
    for (std::size_t t = start; t < end; ++t) {
      const CatchTriangle& tri = cs->outer[t];
      for (const Vec3& p : {tri.a, Vec3(tri.a + tri.e1), Vec3(tri.a + tri.e2)}) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    }
    cs->group_box.push_back({lo, hi});
  }
  return cs;
}

}  // namespace pourlab::liquid
