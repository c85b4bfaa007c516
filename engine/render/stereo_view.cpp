// The eyes of a stereo or head-coupled frame (stereo_view.hpp).
#include "render/stereo_view.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "render/frame_geometry.hpp"

namespace pourlab::render {

double stereo_scale(const Camera& camera, const StereoView& stereo) {
  const double distance = (camera.target - camera.eye).norm();
  const double half_height = distance * std::tan(camera.fov_y_deg * std::numbers::pi / 360.0);
  return 2.0 * half_height / stereo.screen_height_cm;
}

Eigen::Matrix4f frustum(float l, float r, float b, float t, float n, float f) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = 2.0f * n / (r - l);
  m(0, 2) = (r + l) / (r - l);
  m(1, 1) = 2.0f * n / (t - b);
  m(1, 2) = (t + b) / (t - b);
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2.0f * f * n / (n - f);
  m(3, 2) = -1.0f;
  return m;
}

EyeCamera eye_camera(const Camera& camera, const StereoView& stereo, Eye which, float znear, float zfar) {
  // The screen's frame: its centre at the target, its axes the camera's (look_at's rows:
  // right, up, and the axis towards the viewer).
  const Eigen::Matrix4f look = look_at(camera.eye.cast<float>(), camera.target.cast<float>());
  const Eigen::Vector3d right = look.block<1, 3>(0, 0).transpose().cast<double>();
  const Eigen::Vector3d up = look.block<1, 3>(1, 0).transpose().cast<double>();
  const Eigen::Vector3d back = look.block<1, 3>(2, 0).transpose().cast<double>();
  const double s = stereo_scale(camera, stereo);

  Eigen::Vector3d head = stereo.head.value_or(Eigen::Vector3d(0, 0, stereo.viewing_distance_cm));
  head.z() = std::max(head.z(), kNearestHeadCm);
  const double side = which == Eye::left ? -0.5 : which == Eye::right ? 0.5 : 0.0;
  const Eigen::Vector3d local = s * (head + Eigen::Vector3d(side * stereo.eye_separation_cm, 0, 0));

  EyeCamera c;
  const Eigen::Vector3d eye = camera.target + local.x() * right + local.y() * up + local.z() * back;
  c.eye = eye.cast<float>();
  // Parallel axes: the eye's view is the camera's rotation, moved to the eye.
  c.view = look;
  c.view(0, 3) = static_cast<float>(-right.dot(eye));
  c.view(1, 3) = static_cast<float>(-up.dot(eye));
  c.view(2, 3) = static_cast<float>(-back.dot(eye));
  // The screen's edges seen from the eye, scaled to the near plane.
  const double half_w = 0.5 * s * stereo.screen_width_cm, half_h = 0.5 * s * stereo.screen_height_cm;
  const double k = znear / local.z();
  c.projection = frustum(static_cast<float>((-half_w - local.x()) * k), static_cast<float>((half_w - local.x()) * k),
                         static_cast<float>((-half_h - local.y()) * k), static_cast<float>((half_h - local.y()) * k),
                         znear, zfar);
  return c;
}

}  // namespace pourlab::render
