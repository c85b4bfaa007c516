// The sloshing surface's pure parts: the closed-form frequencies, the damping formula, the
// equivalent-tank mode of any convex vessel, the liquid's orientation and one step of (S)
// (see slosh.hpp; docs/slosh.md measures them).
#include "liquid/slosh.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/angles.hpp"

namespace pourlab::liquid {

using geometry::Mat3;
using geometry::Vec3;

namespace {

/// w^2 = g kappa tanh(kappa h), never NaN: 0 for no depth or no width.
double mode_frequency(double kappa, double depth, double g) {
  if (!(kappa > 0) || !(depth > 0) || !(g > 0)) return 0;
  return std::sqrt(g * kappa * std::tanh(kappa * depth));
}

}  // namespace

double cylinder_slosh_frequency(double radius, double depth, double g) {
  return radius > 0 ? mode_frequency(kCylinderModeK / radius, depth, g) : 0.0;
}

double box_slosh_frequency(double length, double depth, double g) {
  return length > 0 ? mode_frequency(kPi / length, depth, g) : 0.0;
}

double slosh_damping_ratio(double nu, double radius, double depth, double g) {
  if (!(radius > 0) || !(depth > 0) || !(g > 0) || !(nu >= 0)) return kSurfaceDamping;
  const double x = std::min(1.84 * depth / radius, 50.0);  // sinh and cosh stay finite
  const double fill = 1.0 + 0.318 / std::sinh(x) * (1.0 + (1.0 - depth / radius) / std::cosh(x));
  const double delta = 4.98 * std::sqrt(nu) * std::pow(radius, -0.75) * std::pow(g, -0.25) * fill;
  const double zeta = delta / (2.0 * kPi) + kSurfaceDamping;
  return std::isfinite(zeta) ? std::clamp(zeta, 0.0, 2.0) : 2.0;
}

SloshMode slosh_mode(const geometry::Shape& shape, const geometry::Orientation& o, double volume_cc,
                     double g, double nu) {
  SloshMode m;
  if (!(volume_cc > 0) || !(g > 0)) return m;
  const Mat3 rot = geometry::rotation(o);
  const Vec3 up = Vec3::UnitY();
  // The axes: the vessel's x axis laid flat (its z if x stands upright), so an upright box's
  // axes are its sides whatever its spin.
  Vec3 e0 = rot.col(0) - rot.col(0).y() * up;
  if (e0.squaredNorm() < 1e-6) e0 = rot.col(2) - rot.col(2).y() * up;
  if (e0.squaredNorm() < 1e-12) e0 = Vec3::UnitX();
  e0.normalize();
  m.axis[0] = e0;
  m.axis[1] = e0.cross(up);
  const Vec3 u = rot.transpose() * up;
  const Vec3 a0 = rot.transpose() * m.axis[0], a1 = rot.transpose() * m.axis[1];
  const double level = shape.level_up(u, volume_cc);
  const double area = shape.surface_area_up(u, level);
  // The surface polygon: where the cavity's triangles cross the level plane u.p = level.
  // Each vertex's height over the plane is computed once (a vertex is shared by about six
  // triangles, and the edge loop computed it at each of its edges' ends: most of the mode's
  // cost), and a triangle wholly on one side is skipped; the crossings, their order and so
  // their sum are exactly those of the loop over every edge.
  const geometry::Mesh& mesh = shape.cavity_mesh();
  std::vector<double> height(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) height[i] = u.dot(mesh.vertices[i]) - level;
  double lo0 = 1e300, hi0 = -1e300, lo1 = 1e300, hi1 = -1e300;
  Vec3 sum = Vec3::Zero();
  int count = 0;
  for (const auto& t : mesh.triangles) {
    const std::size_t ix[3] = {static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                               static_cast<std::size_t>(t[2])};
    const bool below0 = height[ix[0]] < 0;
    if (below0 == (height[ix[1]] < 0) && below0 == (height[ix[2]] < 0)) continue;
    for (int i = 0; i < 3; ++i) {
      const std::size_t a = ix[i], b = ix[(i + 1) % 3];
      const Vec3& p = mesh.vertices[a];
      const Vec3& q = mesh.vertices[b];
      const double dp = height[a], dq = height[b];
      if ((dp < 0) == (dq < 0)) continue;
      const Vec3 x = p + (dp / (dp - dq)) * (q - p);
      const double s0 = a0.dot(x), s1 = a1.dot(x);
      lo0 = std::min(lo0, s0);
      hi0 = std::max(hi0, s0);
      lo1 = std::min(lo1, s1);
      hi1 = std::max(hi1, s1);
      sum += x;
      ++count;
    }
  }
  const double w0 = hi0 - lo0, w1 = hi1 - lo1;
  if (count < 3 || !(area > 1e-6) || !(w0 > 1e-3) || !(w1 > 1e-3)) return m;
  m.area = area;
  m.depth = volume_cc / area;
  m.width[0] = w0;
  m.width[1] = w1;
  m.centre_local = sum / static_cast<double>(count);
  // kappa W from the circle's 2 k to the rectangle's pi as the fill of the box goes from pi/4
  // to 1 (an upright cylinder and box get their closed forms).
  const double fill = std::clamp(area / (w0 * w1), 0.25 * kPi, 1.0);
  const double f = (fill - 0.25 * kPi) / (1.0 - 0.25 * kPi);
  const double kappa_w = (1.0 - f) * 2.0 * kCylinderModeK + f * kPi;
  for (int i = 0; i < 2; ++i) {
    m.omega[i] = mode_frequency(kappa_w / m.width[i], m.depth, g);
    m.zeta[i] = slosh_damping_ratio(nu, 0.5 * m.width[i], m.depth, g);
  }
  m.valid = m.omega[0] > 0 && m.omega[1] > 0 && std::isfinite(m.omega[0]) && std::isfinite(m.omega[1]);
  return m;
}

geometry::Orientation orientation_of(const Mat3& r) {
  // R = Rz(theta) Rx(phi) Ry(psi): its y column is (-cos phi sin theta, cos phi cos theta,
  // sin phi) and its z row (-cos phi sin psi, sin phi, cos phi cos psi).
  geometry::Orientation o;
  const double c = std::hypot(r(0, 1), r(1, 1));
  o.phi = std::atan2(r(2, 1), c);
  if (c > 1e-9) {
    o.theta = std::atan2(-r(0, 1), r(1, 1));
    o.psi = std::atan2(-r(2, 0), r(2, 2));
  } else {
    // The vessel's axis lies along world z: only theta + psi is defined; take psi = 0, so
    // R = Rz(theta) Rx(phi) and its x column is (cos theta, sin theta, 0).
    o.theta = std::atan2(r(1, 0), r(0, 0));
    o.psi = 0;
  }
  return o;
}

geometry::Orientation liquid_orientation(const Mat3& rot, const Vec3& n) {
  const Mat3 q = Eigen::Quaterniond::FromTwoVectors(n, Vec3::UnitY()).toRotationMatrix();
  return orientation_of(q * rot);
}

void slosh_axis_step(double& x, double& v, double omega, double zeta, double eq, double dt) {
  const double a = 0.5 * dt, w2 = omega * omega, c = 2.0 * zeta * omega;
  const double v1 = (v * (1.0 - a * a * w2 - a * c) - 2.0 * a * w2 * (x - eq)) / (1.0 + a * a * w2 + a * c);
  x += a * (v + v1);
  v = v1;
}

}  // namespace pourlab::liquid
