#pragma once
// The sloshing surface (issue 17, docs/slosh.md): the liquid at rest in a vessel keeps a plane
// surface through its exact volume, but the plane's normal follows a damped oscillator for
// the first sloshing mode in each horizontal direction of the vessel (the equivalent
// pendulum of sloshing theory: H. N. Abramson (ed.), "The Dynamic Behavior of Liquids in
// Moving Containers", NASA SP-106, 1966; R. A. Ibrahim, "Liquid Sloshing Dynamics", 2005).
//
// State: s, the surface's slope as a horizontal world vector (the normal is
// normalize(up + s), so s = tan of the tilt), and its rate. Per horizontal axis e of the
// vessel, with the mode's natural frequency w and damping ratio z,
//
//   s'' + 2 z w s' + w^2 (s - a_h / g) = 0,                                              (S)
//
// where a_h is the horizontal acceleration of the vessel-fixed point at the surface's centre
// (linear and angular acceleration of the vessel both enter through it): under a steady
// acceleration the surface settles where the effective gravity g - a puts it.
//
// Everything here is pure: the world keeps the state (slosh_vessels.cpp) and asks these.
#include <cstdint>

#include "geometry/geometry.hpp"

namespace pourlab::liquid {

/// k of the first antisymmetric mode of an upright circular cylinder (the first zero of J1').
inline constexpr double kCylinderModeK = 1.8412;
/// The most the surface may slope (tan of 45 degrees): linear theory has long stopped
/// holding there (the surface breaks), and it keeps the plane well defined at any drive.
inline constexpr double kMaxSloshSlope = 1.0;

/// w of the first mode of an upright circular cylinder of radius R filled to depth h:
/// w^2 = (g k / R) tanh(k h / R), k = 1.8412 (Abramson, NASA SP-106, ch. 2).
double cylinder_slosh_frequency(double radius, double depth, double g);
/// w of the first mode of a rectangular tank of length L (along the motion) filled to h:
/// w^2 = (g pi / L) tanh(pi h / L).
double box_slosh_frequency(double length, double depth, double g);
/// Damping ratio of the first mode from the boundary layer at the walls (the
/// Mikishev-Dorozhkin formula for a circular cylinder, NASA SP-106 ch. 4): logarithmic
/// decrement delta = 4.98 nu^(1/2) R^(-3/4) g^(-1/4) [1 + 0.318 / sinh(1.84 h / R) (1 +
/// (1 - h / R) / cosh(1.84 h / R))], z = delta / (2 pi); plus kSurfaceDamping for what the
/// contact line and a contaminated free surface add. nu in cm^2/s. Clamped to [0, 2].
double slosh_damping_ratio(double kinematic_viscosity, double radius, double depth, double g);
/// The part of the damping ratio not from the wall boundary layer: contact-line and
/// surface-film dissipation, of the same order as the boundary layer's for water in small
/// containers (G. H. Keulegan, "Energy dissipation in standing waves in rectangular basins",
/// J. Fluid Mech. 6, 1959). An assumed value, named here; not fitted.
inline constexpr double kSurfaceDamping = 0.01;

/// The first mode of a vessel's liquid at one orientation and volume, per horizontal axis.
struct SloshMode {
  bool valid = false;   // false: no surface to slosh (empty, too shallow, mouth down)
  geometry::Vec3 axis[2];  // the horizontal axes (world), e0 from the vessel's x axis
  double omega[2] = {0, 0};  // natural frequency (rad/s)
  double zeta[2] = {0, 0};   // damping ratio
  double width[2] = {0, 0};  // extent of the surface along each axis (cm)
  double depth = 0;          // equivalent depth V / A (cm)
  double area = 0;           // surface area A (cm^2)
  geometry::Vec3 centre_local = geometry::Vec3::Zero();  // surface centre (vessel frame)
};

/// The equivalent-tank mode of any convex vessel: width W along each axis from the surface
/// polygon (the cavity mesh cut by the level plane), depth V / A, and a wavenumber kappa W
/// between the circle's 2 k = 3.6824 and the rectangle's pi by the polygon's fill of its box,
/// A / (W0 W1) (pi / 4 for a circle, 1 for a rectangle): w^2 = g kappa tanh(kappa h). For an
/// upright cylinder and box this is the closed form (up to the mesh); docs/slosh.md measures
/// the rest. nu is the liquid's kinematic viscosity (cm^2/s).
SloshMode slosh_mode(const geometry::Shape& shape, const geometry::Orientation& o, double volume_cc,
                     double g, double kinematic_viscosity);

/// The orientation at which the vessel, with the liquid's surface level, has the surface it
/// has with normal `n` (world, unit): the vessel turned by the rotation that takes n to world
/// up. Capacity, level, pour point and lip flow at it are those of the sloshing plane.
geometry::Orientation liquid_orientation(const geometry::Mat3& rot, const geometry::Vec3& n);
/// R = Rz(theta) Rx(phi) Ry(psi) back to the angles (geometry::rotation's inverse).
geometry::Orientation orientation_of(const geometry::Mat3& rot);

/// One step of (S) on one axis by the trapezoidal rule (unconditionally stable, no
/// numerical damping, period error (w dt)^2 / 12): `eq` is a_h / g over the step.
void slosh_axis_step(double& slope, double& rate, double omega, double zeta, double eq, double dt);

}  // namespace pourlab::liquid
