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
#include <fstream>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "tracker/tracker.hpp"

namespace pourlab::tracker {

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

Matrix3d ry(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitY()).toRotationMatrix(); }

/// `a` moved by a multiple of 2 pi to lie within pi of `near`.
double unwrap(double a, double near) {
  const double two_pi = 2 * std::numbers::pi;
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
  pose.position = scene_position(r.position_cm());
  pose.orientation = decompose(vessel_rotation(r.attitude()), previous);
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
  c.scene_origin = m.scene_a;
  c.level = m.level.normalized();
  validate(c);
  return c;
}

std::string to_json(const Calibration& c) {
  using nlohmann::json;
  json j;
  j["format"] = "pourlab-calibration";
  j["version"] = 1;
  json axes = json::array();
  for (int r = 0; r < 3; ++r) axes.push_back({c.axes(r, 0), c.axes(r, 1), c.axes(r, 2)});
  j["axes"] = axes;
  j["yaw_deg"] = c.yaw * 180 / std::numbers::pi;
  j["gain"] = c.gain;
  j["tracker_origin_cm"] = {c.tracker_origin.x(), c.tracker_origin.y(), c.tracker_origin.z()};
  j["scene_origin_cm"] = {c.scene_origin.x(), c.scene_origin.y(), c.scene_origin.z()};
  j["level_quaternion"] = {c.level.w(), c.level.x(), c.level.y(), c.level.z()};
  return j.dump(2) + "\n";
}

Calibration calibration_from_json(std::string_view text, const std::string& where) {
  using nlohmann::json;
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(at(where, "not valid JSON (byte " + std::to_string(e.byte) + ")"));
  }
  if (!j.is_object() || j.value("format", "") != "pourlab-calibration")
    throw InputError(at(where, "not a calibration file (expected \"format\": \"pourlab-calibration\")"));
  if (j.value("version", 0) != 1) throw InputError(at(where, "unknown calibration version; expected 1"));
  const auto number = [&](const json& v, const std::string& name) {
    if (!v.is_number()) throw InputError(at(where, "'" + name + "' must be a number"));
    return v.get<double>();
  };
  const auto field = [&](const std::string& name) -> const json& {
    if (!j.contains(name)) throw InputError(at(where, "missing '" + name + "'"));
    return j.at(name);
  };
  const auto vector = [&](const std::string& name, std::size_t n) {
    const json& v = field(name);
    if (!v.is_array() || v.size() != n)
      throw InputError(at(where, "'" + name + "' must be an array of " + std::to_string(n) + " numbers"));
    std::vector<double> out;
    for (const auto& x : v) out.push_back(number(x, name));
    return out;
  };
  Calibration c;
  const json& axes = field("axes");
  if (!axes.is_array() || axes.size() != 3) throw InputError(at(where, "'axes' must be 3 rows of 3 numbers"));
  for (int r = 0; r < 3; ++r) {
    if (!axes[r].is_array() || axes[r].size() != 3) throw InputError(at(where, "'axes' must be 3 rows of 3 numbers"));
    for (int k = 0; k < 3; ++k) c.axes(r, k) = number(axes[r][k], "axes");
  }
  c.yaw = number(field("yaw_deg"), "yaw_deg") * std::numbers::pi / 180;
  c.gain = number(field("gain"), "gain");
  const auto t = vector("tracker_origin_cm", 3), s = vector("scene_origin_cm", 3), q = vector("level_quaternion", 4);
  c.tracker_origin = {t[0], t[1], t[2]};
  c.scene_origin = {s[0], s[1], s[2]};
  c.level = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  validate_at(c, where);
  c.level.normalize();
  return c;
}

Calibration load_calibration(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(at(path, "cannot read the calibration file"));
  std::stringstream s;
  s << in.rdbuf();
  return calibration_from_json(s.str(), path);
}

void save_calibration(const Calibration& c, const std::string& path) {
  validate(c);
  std::ofstream out(path);
  if (!out) throw InputError(at(path, "cannot write the calibration file"));
  out << to_json(c);
  if (!out) throw InputError(at(path, "writing the calibration file failed"));
}

}  // namespace pourlab::tracker
