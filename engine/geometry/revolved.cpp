// Exact tilted-plane cut of a frustum or bowl (method in revolved.hpp).
#include "geometry/revolved.hpp"

#include "core/angles.hpp"
#include "geometry/level_solver.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pourlab::geometry {
namespace {

// Below this horizontal component of u the axis is taken as vertical: the plane then cuts
// each slice fully or not at all, and the neglected sliver is O(q) x radius x area, i.e.
// about 1e-13 of the volume.
constexpr double kVerticalAxis = 1e-13;

// x - sin x, without the cancellation of the direct form for small x (a thin segment,
// where the surface grazes the wall): the Taylor series, 9 terms reach 1e-20 for x < 1.
double x_minus_sin(double x) {
  if (x >= 1) return x - std::sin(x);
  const double x2 = x * x;
  double term = x * x2 / 6, sum = 0;
  for (int k = 1; k <= 9; ++k) {
    sum += term;
    term *= -x2 / ((2 * k + 2) * (2 * k + 3));
  }
  return sum;
}

}  // namespace

double RevolvedPart::segment(double r, double c, double& chord) {
  // The thin side of the chord at distance a = |c| from the centre subtends 2 beta with
  // tan(beta) = s / a (s the half chord), and has area r^2 (2 beta - sin 2 beta) / 2.
  const double a = std::abs(c);
  const double s = std::sqrt((r - a) * (r + a));
  chord = 2 * s;
  const double thin = 0.5 * r * r * x_minus_sin(2 * std::atan2(s, a));
  return c < 0 ? thin : kPi * r * r - thin;
}

RevolvedPart::RevolvedPart(Kind kind, double y0, double y1, double r0, double r1)
    : kind_(kind), y0_(y0), y1_(y1), r0_(r0), r1_(r1),
      slope_(kind == Kind::kFrustum ? (r1 - r0) / (y1 - y0) : 0) {
  tolerance_ = 1e-12 * std::max({std::abs(y0), std::abs(y1), r0, r1});
  const GaussLegendre<kNodes> g;
  for (int i = 0; i < kNodes; ++i) {
    offset_[i] = -0.5 * std::cos(kPi * g.node[i]);
    weight_[i] = g.weight[i] * 0.5 * kPi * std::sin(kPi * g.node[i]);
  }
}

double RevolvedPart::solve_level(const Vec3& u, double target, double lo, double hi,
                                 double v_hi, double a_hi) const {
  const double a_lo = kind_ == Kind::kBowl ? 0.0 : -1.0;  // -1: not known
  return pourlab::geometry::solve_level([&](double H) { return cut(u, H); }, target,
                                        LevelEnd{lo, 0, a_lo}, LevelEnd{hi, v_hi, a_hi});
}

RevolvedPart RevolvedPart::frustum(double y0, double y1, double r0, double r1) {
  return RevolvedPart(Kind::kFrustum, y0, y1, r0, r1);
}

RevolvedPart RevolvedPart::bowl(double yc, double R) {
  return RevolvedPart(Kind::kBowl, yc - R, yc, R, 0);
}

double RevolvedPart::radius_at(double y) const {
  if (kind_ == Kind::kFrustum) return r0_ + slope_ * (y - y0_);
  const double Y = y - y1_;
  return std::sqrt(std::max(0.0, r0_ * r0_ - Y * Y));
}

double RevolvedPart::full_volume(double ya, double yb) const {
  if (kind_ == Kind::kFrustum) {
    const double ra = radius_at(ya), rb = radius_at(yb);
    return kPi * (yb - ya) * (ra * ra + ra * rb + rb * rb) / 3.0;
  }
  // With z = y - y0 the distance above the pole, rho^2 = z (2R - z), whose integral
  // R z^2 - z^3 / 3 is taken in a factored form that keeps thin slabs at the pole exact.
  const double za = ya - y0_, zb = yb - y0_;
  return kPi * (zb - za) * (r0_ * (zb + za) - (zb * zb + zb * za + za * za) / 3.0);
}

double RevolvedPart::volume() const { return full_volume(y0_, y1_); }

Cut RevolvedPart::cut(const Vec3& u, double H) const {
  const double q = std::hypot(u.x(), u.z());
  const double uy = u.y();
  Cut out;
  if (q < kVerticalAxis) {
    // Liquid is {uy y < H}: below y* for an upright axis, above it for an inverted one.
    const double ys = H / uy;
    if (uy > 0) {
      const double top = std::clamp(ys, y0_, y1_);
      out.volume = full_volume(y0_, top);
      if (ys > y0_ && ys <= y1_) out.area = kPi * std::pow(radius_at(ys), 2);
    } else {
      const double bot = std::clamp(ys, y0_, y1_);
      out.volume = full_volume(bot, y1_);
      if (ys >= y0_ && ys < y1_) out.area = kPi * std::pow(radius_at(ys), 2);
    }
    return out;
  }
  // Kinks: where c(y) = +-rho(y). At most two per sign.
  std::array<double, 6> y{};
  int n = 0;
  y[n++] = y0_;
  y[n++] = y1_;
  auto add = [&](double v) {
    if (v > y0_ && v < y1_) y[n++] = v;
  };
  if (kind_ == Kind::kFrustum) {
    // (H - uy y)/q = +-(r0 + k (y - y0))  =>  y (uy +- q k) = H -+ q (r0 - k y0)
    const double k = slope_, base = r0_ - slope_ * y0_;
    const double dp = uy + q * k, dm = uy - q * k;
    if (std::abs(dp) > 1e-300) add((H - q * base) / dp);
    if (std::abs(dm) > 1e-300) add((H + q * base) / dm);
  } else {
    // Y = y - yc, H' = H - uy yc: (H' - uy Y)^2 = q^2 (R^2 - Y^2), and uy^2 + q^2 = 1, so
    // Y = H' uy +- q sqrt(R^2 - H'^2).
    const double Hc = H - uy * y1_;
    const double disc = r0_ * r0_ - Hc * Hc;
    if (disc > 0) {
      const double s = q * std::sqrt(disc);
      add(y1_ + Hc * uy + s);
      add(y1_ + Hc * uy - s);
    }
  }
  // Insertion sort, which is what std::sort does for fewer than 16 (so the same order, ties
  // included): GCC 12 warns of std::sort's 16-element bound on a 6-element array at -O3.
  for (int i = 1; i < n; ++i)
    for (int j = i; j > 0 && y[j] < y[j - 1]; --j) std::swap(y[j], y[j - 1]);
  const double inv_q = 1.0 / q;
  for (int i = 0; i + 1 < n; ++i) {
    const double a = y[i], b = y[i + 1];
    const double L = b - a;
    if (!(L > 0)) continue;
    const double m = 0.5 * (a + b);
    const double rm = radius_at(m), cm = (H - uy * m) * inv_q;
    if (cm >= rm) {
      out.volume += full_volume(a, b);
      continue;
    }
    if (cm <= -rm) continue;
    double v = 0, w = 0;
    for (int j = 0; j < kNodes; ++j) {
      const double yj = m + L * offset_[j];
      const double r = radius_at(yj);
      const double c = (H - uy * yj) * inv_q;
      if (c >= r) {
        v += weight_[j] * kPi * r * r;
      } else if (c > -r) {
        double chord;
        v += weight_[j] * segment(r, c, chord);
        w += weight_[j] * chord;
      }
    }
    out.volume += L * v;
    out.area += L * w * inv_q;
  }
  out.volume = std::clamp(out.volume, 0.0, volume());
  return out;
}

double RevolvedPart::lowest(const Vec3& u) const {
  const double q = std::hypot(u.x(), u.z());
  if (kind_ == Kind::kFrustum) return std::min(u.y() * y0_ - q * r0_, u.y() * y1_ - q * r1_);
  // Ball minimum -R u lies in the bowl (Y <= 0) when uy >= 0; otherwise on the rim circle.
  return u.y() >= 0 ? u.y() * y1_ - r0_ : u.y() * y1_ - q * r0_;
}

double RevolvedPart::highest(const Vec3& u) const {
  const double q = std::hypot(u.x(), u.z());
  if (kind_ == Kind::kFrustum) return std::max(u.y() * y0_ + q * r0_, u.y() * y1_ + q * r1_);
  return u.y() <= 0 ? u.y() * y1_ + r0_ : u.y() * y1_ + q * r0_;
}

bool RevolvedPart::contains(const Vec3& p) const {
  if (p.y() < y0_ - tolerance_ || p.y() > y1_ + tolerance_) return false;
  const double r = radius_at(std::clamp(p.y(), y0_, y1_)) + tolerance_;
  if (kind_ == Kind::kBowl) {
    const Vec3 d(p.x(), p.y() - y1_, p.z());
    return d.norm() <= r0_ + tolerance_;
  }
  return p.x() * p.x() + p.z() * p.z() <= r * r;
}

double RevolvedPart::reach() const {
  if (kind_ == Kind::kBowl) return std::abs(y1_) + r0_;
  return std::max(std::hypot(y0_, r0_), std::hypot(y1_, r1_));
}

void RevolvedPart::append_mesh(Mesh& mesh, bool open) const {
  constexpr int kAround = 64;
  const int rings = kind_ == Kind::kFrustum ? 2 : 17;
  const int base = static_cast<int>(mesh.vertices.size());
  // Rings from the top (i = 0) down; a bowl's last ring is the pole.
  for (int i = 0; i < rings; ++i) {
    double y, r;
    if (kind_ == Kind::kFrustum) {
      y = i == 0 ? y1_ : y0_;
      r = i == 0 ? r1_ : r0_;
    } else {
      const double a = 0.5 * kPi * i / (rings - 1);  // angle below the rim plane
      y = y1_ - r0_ * std::sin(a);
      r = r0_ * std::cos(a);
    }
    for (int j = 0; j < kAround; ++j) {
      const double t = 2 * kPi * j / kAround;
      mesh.vertices.emplace_back(r * std::cos(t), y, r * std::sin(t));
    }
  }
  auto at = [&](int i, int j) { return base + i * kAround + (j % kAround); };
  // Around in +t = from +x towards +z (clockwise seen from above, since x cross z = -y):
  // (top j, top j+1, bottom j+1) then has the outward normal.
  for (int i = 0; i + 1 < rings; ++i)
    for (int j = 0; j < kAround; ++j) {
      mesh.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  auto cap = [&](int ring, bool up) {
    const int centre = static_cast<int>(mesh.vertices.size());
    mesh.vertices.emplace_back(0, ring == 0 ? y1_ : y0_, 0);
    for (int j = 0; j < kAround; ++j) {
      if (up) mesh.triangles.push_back({centre, at(ring, j + 1), at(ring, j)});
      else mesh.triangles.push_back({centre, at(ring, j), at(ring, j + 1)});
    }
  };
  if (kind_ == Kind::kFrustum) cap(1, false);
  if (!open) cap(0, true);
}

}  // namespace pourlab::geometry
