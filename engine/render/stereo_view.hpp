#pragma once
// The eyes of a stereo or head-coupled frame (render.hpp, StereoView): where each eye stands
// in the world and its off-axis frustum through the screen's rectangle. A pure function of
// the camera and the viewer, so tests check the geometry without a context. Private to
// engine/render.
#include <Eigen/Core>

#include "render/render.hpp"

namespace pourlab::render {

enum class Eye { centre, left, right };

/// One eye's camera: its position (world) and the matrices the passes use.
struct EyeCamera {
  Eigen::Vector3f eye = Eigen::Vector3f::Zero();
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();
};

/// The closest a head may come to the screen's plane (real cm): a tracked head nearer than
/// this (or behind the screen, a glitch) is held at it, so the frustum stays finite.
constexpr double kNearestHeadCm = 5.0;

/// World cm per real cm: the screen's rectangle in the world is the mono picture's at the
/// target's depth, 2 |target - eye| tan(fov / 2) high, and the real one screen_height_cm.
double stereo_scale(const Camera& camera, const StereoView& stereo);

/// Where `eye` stands and what it sees. The eyes are the head's midpoint (StereoView::head,
/// else straight in front of the screen's centre at the viewing distance) plus or minus half
/// the separation along the screen's x; every eye looks along the camera's axis (parallel
/// axes, no toe-in) and its frustum's edges pass through the screen's edges:
///   left = (-W/2 - x) n / z, right = (W/2 - x) n / z, bottom = (-H/2 - y) n / z, top = ...
/// for an eye at (x, y, z) in the screen's frame (world units). So a point on the screen's
/// plane lands on the same pixel for both eyes, and one at depth d behind it (real cm) is
/// apart by e d / (D + d) on the screen (e the separation, D the eyes' distance).
EyeCamera eye_camera(const Camera& camera, const StereoView& stereo, Eye eye, float znear, float zfar);

/// glFrustum's matrix: the view volume through [l, r] x [b, t] at depth n, to depth f.
Eigen::Matrix4f frustum(float l, float r, float b, float t, float n, float f);

}  // namespace pourlab::render
