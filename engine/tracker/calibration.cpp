// Calibration: from the tracker's frame (source frame, +z down, cm) to the scene (y up, cm)
// and from the receiver's attitude to the vessel's theta, phi, psi.
//
// Position.  p_scene = scene_origin + gain * S (p - tracker_origin), S = Ry(yaw) * axes.
//   `axes` is the fixed change of axes from the source's mounting (z down) to the scene
//   (y up); `yaw` turns the source's heading onto the scene's, measured from two marks.
//
// Orientation.  Let C be the cup's axes in source coordinates and M the receiver's
//   mounting on the cup (receiver axes in cup coordinates): the tracker reports A = C M.
//   With the cup held level (its axes the scene's) A = L, so C0 = S^T and M = S L. Then
//   C = A M^T = A L^T S^T, and the vessel's rotation in the scene is
//       R = S C = S A L^T S^T,
//   which is the identity at the level pose and turns about the same axis the real cup
//   turns about. The mounting M never has to be known.
#include <cmath>
#include <numbers>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "tracker/tracker.hpp"

namespace pourlab::tracker {

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

Matrix3d ry(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitY()).toRotationMatrix(); }

/// `a` moved by a multiple of 2 pi to lie within pi of `near`.
double unwrap(double a, double near) {
  const double two_pi = 2 * kPi;
  return a - two_pi * std::round((a - near) / two_pi);
}

}  // namespace

Matrix3d Calibration::to_scene() const { return ry(yaw) * axes; }

Vector3d Calibration::scene_position(const Vector3d& p) const {
  return scene_origin + gain * (to_scene() * (p - tracker_origin));
}

Matrix3d Calibration::vessel_rotation(const Eigen::Quaterniond& attitude) const {
  const Matrix3d S = to_scene();
  return S * attitude.toRotationMatrix() * level.toRotationMatrix().transpose() * S.transpose();
}

geometry::Pose Calibration::vessel_pose(const Record& r, const geometry::Orientation& previous) const {
  geometry::Pose pose;
  const Matrix3d R = vessel_rotation(r.attitude());
  pose.position = scene_position(r.position_cm()) + R * receiver_offset;
  pose.orientation = decompose(R, previous);
  return pose;
}

geometry::Orientation decompose(const Matrix3d& R, const geometry::Orientation& previous) {
  // R e_y = Rz(theta) Rx(phi) e_y = (-sin(theta) cos(phi), cos(theta) cos(phi), sin(phi)):
  // the vessel's up axis gives phi (atan2, well conditioned near +-pi/2 where asin is not)
  // and, unless cos(phi) = 0, theta.
  const Vector3d up = R.col(1);
  const double horizontal = std::hypot(up.x(), up.y());
  geometry::Orientation o;
  o.phi = std::atan2(up.z(), horizontal);
  // At cos(phi) = 0 the up axis is along z and Rz(theta) Rx(+-pi/2) = Rx(+-pi/2) Ry(+-theta):
  // theta and psi blur into one angle. Keep theta as it was and let psi take the rest.
  o.theta = horizontal > 1e-9 ? unwrap(std::atan2(-up.x(), up.y()), previous.theta) : previous.theta;
  // What remains after undoing theta and phi is Ry(psi) = [[c, 0, s], [0, 1, 0], [-s, 0, c]].
  const Matrix3d rest = Eigen::AngleAxisd(-o.phi, Vector3d::UnitX()).toRotationMatrix() *
                        Eigen::AngleAxisd(-o.theta, Vector3d::UnitZ()).toRotationMatrix() * R;
  o.psi = unwrap(std::atan2(rest(0, 2), rest(0, 0)), previous.psi);
  return o;
}

namespace {

void validate_at(const Calibration& c, const std::string& where) {
  const auto finite = [](const auto& m) { return m.allFinite(); };
  if (!finite(c.axes) || (c.axes * c.axes.transpose() - Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
      c.axes.determinant() < 0)
    throw InputError(at(where, "'axes' must be a rotation (orthonormal rows, right-handed)"));
  if (!std::isfinite(c.yaw)) throw InputError(at(where, "'yaw_deg' must be a number"));
  if (!(c.gain > 0) || !std::isfinite(c.gain)) throw InputError(at(where, "'gain' must be a positive number"));
  if (!finite(c.tracker_origin) || !finite(c.scene_origin))
    throw InputError(at(where, "origins must be finite numbers"));
  if (!finite(c.receiver_offset) || c.receiver_offset.norm() > 1000)
    throw InputError(at(where, "'receiver_offset_cm' must be finite numbers within 10 m"));
  // A screen from a phone's (5 cm) to a wall's (10 m), eyes 10 cm to 10 m away.
  const auto within = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  if (!within(c.screen_width_cm, 5, 1000) || !within(c.screen_height_cm, 5, 1000))
    throw InputError(at(where, "'screen_size_cm' must be [width, height] of the picture as shown, each 5..1000 cm"));
  if (!within(c.viewing_distance_cm, 10, 1000))
    throw InputError(at(where, "'viewing_distance_cm' must be the eyes' distance from the screen, 10..1000 cm"));
  // Within 100 m as a tracker's records are (opentrack's packet bound): at 1e300 the head's
  // offset made the eyes' frustum inf - inf = NaN.
  if (c.head_rest && !(c.head_rest->allFinite() && c.head_rest->cwiseAbs().maxCoeff() <= 1e4))
    throw InputError(at(where, "'head_rest_cm' must be 3 finite numbers, each within 100 m (10000 cm)"));
  if (!c.level.coeffs().allFinite() || std::abs(c.level.norm() - 1) > 1e-3)
    throw InputError(at(where, "'level_quaternion' must be a unit quaternion [w, x, y, z]"));
}

}  // namespace

void validate(const Calibration& c) { validate_at(c, "calibration"); }

Calibration calibrate(const CalibrationMarks& m, const Matrix3d& axes, double fixed_gain) {
  const Vector3d d_tracker = m.mark_b - m.mark_a;
  const Vector3d d_scene = m.scene_b - m.scene_a;
  if (d_tracker.norm() < 2.0)
    throw InputError("calibration: the two marks are only " + std::to_string(d_tracker.norm()).substr(0, 4) +
                     " cm apart; move the cup to the second mark before confirming");
  const Vector3d d_axes = axes * d_tracker;  // in scene axes, before the yaw
  if (std::hypot(d_axes.x(), d_axes.z()) < 1.0 || std::hypot(d_scene.x(), d_scene.z()) < 1e-9)
    throw InputError("calibration: the marks are one above the other; put them side by side on the table");
  // Ry(a) adds a to a horizontal vector's angle measured from +z towards +x.
  const auto heading = [](const Vector3d& v) { return std::atan2(v.x(), v.z()); };
  Calibration c;
  c.axes = axes;
  c.yaw = unwrap(heading(d_scene) - heading(d_axes), 0);
  c.gain = fixed_gain > 0 ? fixed_gain : d_scene.norm() / d_tracker.norm();
  c.tracker_origin = m.mark_a;
  // Level on mark A the vessel (at scene_origin + offset) must stand at scene A.
  c.receiver_offset = m.receiver_offset;
  c.scene_origin = m.scene_a - m.receiver_offset;
  c.level = m.level.normalized();
  validate(c);
  return c;
}

}  // namespace pourlab::tracker
