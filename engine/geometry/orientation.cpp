// Orientation of a vessel: R = Rz(theta) Rx(phi) Ry(psi) (docs/model.md section 2).
#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "geometry/geometry.hpp"

namespace pourlab::geometry {

Mat3 rotation(const Orientation& o) {
  const double ct = std::cos(o.theta), st = std::sin(o.theta);
  const double cp = std::cos(o.phi), sp = std::sin(o.phi);
  const double cs = std::cos(o.psi), ss = std::sin(o.psi);
  Mat3 rz, rx, ry;
  rz << ct, -st, 0, st, ct, 0, 0, 0, 1;
  rx << 1, 0, 0, 0, cp, -sp, 0, sp, cp;
  ry << cs, 0, ss, 0, 1, 0, -ss, 0, cs;
  return rz * rx * ry;
}

namespace {
double angle_towards(double a, double b, double f) { return a + f * std::remainder(b - a, 2.0 * kPi); }
}  // namespace

Pose interpolate(const Pose& a, const Pose& b, double f) {
  if (f >= 1.0) return b;
  Pose p;
  p.position = a.position + f * (b.position - a.position);
  p.orientation.theta = angle_towards(a.orientation.theta, b.orientation.theta, f);
  p.orientation.phi = angle_towards(a.orientation.phi, b.orientation.phi, f);
  p.orientation.psi = angle_towards(a.orientation.psi, b.orientation.psi, f);
  return p;
}

double tilt_angle(const Orientation& o) {
  // The vessel's up axis in world coordinates is R * (0, 1, 0); its y component is
  // cos(theta) cos(phi) (psi spins about that axis and does not move it).
  const double c = std::clamp(std::cos(o.theta) * std::cos(o.phi), -1.0, 1.0);
  return std::acos(c);
}

Vec3 up_in_vessel(const Orientation& o) {
  // u = Ry(-psi) Rx(-phi) Rz(-theta) (0, 1, 0).
  const double ct = std::cos(o.theta), st = std::sin(o.theta);
  const double cp = std::cos(o.phi), sp = std::sin(o.phi);
  const double cs = std::cos(o.psi), ss = std::sin(o.psi);
  const double x = st, y = ct * cp, z = -ct * sp;
  return {cs * x - ss * z, y, ss * x + cs * z};
}

Orientation orientation_for_up(const Vec3& u) {
  // With psi = 0, u = (sin theta, cos theta cos phi, -cos theta sin phi).
  Orientation o;
  o.theta = std::asin(std::clamp(u.x(), -1.0, 1.0));
  o.phi = std::atan2(-u.z(), u.y());
  return o;
}

}  // namespace pourlab::geometry
