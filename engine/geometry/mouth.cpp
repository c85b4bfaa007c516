// Pour point and weir crest width of a vessel's mouth (see mouth.hpp).
#include "geometry/mouth.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pourlab::geometry {

Mouth Mouth::circle(double y, double r) {
  Mouth m;
  m.round_ = true;
  m.y_ = y;
  m.r_ = r;
  m.tolerance_ = 1e-12 * std::max(std::abs(y), r);
  return m;
}

Mouth Mouth::polygon(std::vector<Vec3> loop) {
  Mouth m;
  m.round_ = false;
  double size = 0;
  for (const Vec3& p : loop) size = std::max(size, p.norm());
  m.polygon_ = std::move(loop);
  m.tolerance_ = 1e-12 * size;
  return m;
}

Vec3 Mouth::lowest_point(const Vec3& u) const {
  if (round_) {
    // Steepest descent in the rim plane: -(u_x, u_z) / q.
    const double q = std::hypot(u.x(), u.z());
    if (q <= 1e-15) return {0, y_, r_};
    return {-r_ * u.x() / q, y_, -r_ * u.z() / q};
  }
  std::size_t best = 0;
  for (std::size_t i = 1; i < polygon_.size(); ++i) {
    const double hi = u.dot(polygon_[i]), hb = u.dot(polygon_[best]);
    const Vec3& p = polygon_[i];
    const Vec3& b = polygon_[best];
    if (hi < hb - tolerance_ ||
        (hi <= hb + tolerance_ && (p.z() > b.z() + tolerance_ ||
                                   (p.z() >= b.z() - tolerance_ && p.x() > b.x() + tolerance_))))
      best = i;
  }
  return polygon_[best];
}

double Mouth::lowest_height(const Vec3& u) const {
  if (round_) return u.y() * y_ - r_ * std::hypot(u.x(), u.z());
  double m = u.dot(polygon_[0]);
  for (const Vec3& p : polygon_) m = std::min(m, u.dot(p));
  return m;
}

double Mouth::chord_at(const Vec3& u, double level) const {
  // A convex polygon meets a plane in a segment: the two edge crossings (or an edge lying
  // in the plane, whose ends both count).
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  bool any = false;
  double best = 0;
  const std::size_t n = polygon_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& a = polygon_[i];
    const Vec3& b = polygon_[(i + 1) % n];
    const double ha = u.dot(a) - level, hb = u.dot(b) - level;
    Vec3 p;
    if (std::abs(ha) <= tolerance_) p = a;
    else if ((ha < 0) != (hb < 0) && std::abs(hb) > tolerance_) p = a + (ha / (ha - hb)) * (b - a);
    else continue;
    if (!any) lo = hi = p, any = true;
    best = std::max({best, (p - lo).norm(), (p - hi).norm()});
    hi = p;
  }
  return best;
}

double Mouth::crest_width(const Vec3& u, double dz) const {
  if (!(dz > 0)) return 0;
  if (round_) {
    // Along the steepest descent the rim's height is centre - q t; the lowest point is at
    // t = r, so the plane dz above it cuts the chord at t = r - dz / q, of half-width
    // sqrt(r^2 - t^2); past the centre (t < 0) the widest chord, 2r, is kept.
    const double q = std::hypot(u.x(), u.z());
    const double t = q > 0 ? r_ - dz / q : -r_;
    if (t <= 0) return 2 * r_;
    return 2 * std::sqrt(std::max(0.0, (r_ - t) * (r_ + t)));
  }
  const double base = lowest_height(u);
  double top = base;
  for (const Vec3& p : polygon_) top = std::max(top, u.dot(p));
  if (top - base <= tolerance_) {
    // A level rim: the crest is the whole mouth; report its widest extent (as the circle).
    double w = 0;
    for (const Vec3& a : polygon_)
      for (const Vec3& b : polygon_) w = std::max(w, (a - b).norm());
    return w;
  }
  // The chord is concave in the level over a convex polygon, so its maximum over
  // [base, base + dz] is at a vertex height or at an end.
  const double level = std::min(base + dz, top);
  double w = chord_at(u, level);
  for (const Vec3& p : polygon_) {
    const double hp = u.dot(p);
    if (hp >= base && hp <= level) w = std::max(w, chord_at(u, hp));
  }
  return w;
}

std::vector<Vec3> Mouth::loop(int segments) const {
  if (!round_) return polygon_;
  std::vector<Vec3> out;
  // Counter-clockwise seen from above: from +x towards -z.
  for (int i = 0; i < segments; ++i) {
    const double t = 2 * std::numbers::pi * i / segments;
    out.emplace_back(r_ * std::cos(t), y_, -r_ * std::sin(t));
  }
  return out;
}

double Mouth::reach() const {
  if (round_) return std::hypot(y_, r_);
  double r = 0;
  for (const Vec3& p : polygon_) r = std::max(r, p.norm());
  return r;
}

}  // namespace pourlab::geometry
