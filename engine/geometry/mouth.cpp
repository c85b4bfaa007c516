// Pour point and weir crest width of a vessel's mouth (see mouth.hpp).
#include "geometry/mouth.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pourlab::geometry {
namespace {

// A pseudo-angle of (x, y) != 0 in [0, 4): monotone in the angle, without trigonometry.
double pseudo_angle(double x, double y) {
  const double s = std::abs(x) + std::abs(y);
  const double t = y / s;  // in [-1, 1]
  return x >= 0 ? (y >= 0 ? t : 4 + t) : 2 - t;
}

}  // namespace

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
  // The rim's plane frame (Newell's normal; the loop is planar and convex).
  const std::size_t n = m.polygon_.size();
  Vec3 normal = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) normal += m.polygon_[i].cross(m.polygon_[(i + 1) % n]);
  if (n >= 3 && normal.norm() > 0) {
    normal.normalize();
    m.e1_ = normal.unitOrthogonal();
    m.e2_ = normal.cross(m.e1_);
    // Eight buckets per vertex; each starts at the vertex lowest for its middle direction.
    // A rim of up to kScannedRim vertices finds it by a scan of the loop per bucket; a larger
    // one (a scan per bucket would be quadratic: a minute for 30k vertices) walks on from the
    // previous bucket's vertex, as the lowest vertex turns with the direction around the
    // convex loop -- the whole table in one turn.
    constexpr std::size_t kScannedRim = 1024;
    const int buckets = static_cast<int>(8 * n);
    m.start_.resize(buckets);
    int best = 0;
    for (int k = 0; k < buckets; ++k) {
      const double p = 4.0 * (k + 0.5) / buckets;  // pseudo-angle of the direction (-a, -b)
      const double t = p < 1 ? p : p < 3 ? 2 - p : p - 4;
      const double x = p < 1 || p >= 3 ? 1 - std::abs(t) : -(1 - std::abs(t));
      const Vec3 down = -(x * m.e1_ + t * m.e2_);  // u along the rim plane for (a, b) = -(x, t)
      if (n <= kScannedRim || k == 0) {
        best = 0;
        for (std::size_t i = 1; i < n; ++i)
          if (down.dot(m.polygon_[i]) < down.dot(m.polygon_[best])) best = static_cast<int>(i);
      } else {
        for (const std::size_t step : {std::size_t{1}, n - 1})
          for (std::size_t moves = 0; moves < n; ++moves) {
            const int j = static_cast<int>((best + step) % n);
            if (!(down.dot(m.polygon_[j]) < down.dot(m.polygon_[best]))) break;
            best = j;
          }
      }
      m.start_[k] = best;
    }
  }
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

double Mouth::lowest_by_scan(const Vec3& u) const {
  double m = u.dot(polygon_[0]);
  for (const Vec3& p : polygon_) m = std::min(m, u.dot(p));
  return m;
}

double Mouth::lowest_height(const Vec3& u) const {
  if (round_) return u.y() * y_ - r_ * std::hypot(u.x(), u.z());
  if (polygon_.size() <= 8) return lowest_by_scan(u);  // a small rim: a scan is as fast
  const double a = u.dot(e1_), b = u.dot(e2_);
  if (!(std::abs(a) + std::abs(b) > 1e-9)) return lowest_by_scan(u);  // a level rim
  const int n = static_cast<int>(polygon_.size());
  const int buckets = static_cast<int>(start_.size());
  const int k = std::min(buckets - 1, static_cast<int>(pseudo_angle(-a, -b) * buckets / 4));
  int i = start_[k];
  double h = u.dot(polygon_[i]);
  // Walk downhill; heights around a convex loop are unimodal, so a local minimum is the
  // lowest (up to rounding ties between vertices of a level edge, which have equal heights).
  for (int step : {1, n - 1}) {
    for (int moves = 0; moves < n; ++moves) {
      const int j = (i + step) % n;
      const double hj = u.dot(polygon_[j]);
      if (!(hj < h)) break;
      i = j, h = hj;
    }
  }
  return h;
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
