// The sloshing surface in the world (docs/slosh.md): after place_vessels sets a vessel's pose
// for the step, its surface's slope takes one step of (S) (slosh.hpp), driven by the
// acceleration of the vessel-fixed point at the surface's centre, and the liquid orientation
// the overflow stage pours from is derived from it. A vessel whose surface is still and that
// does not accelerate keeps the values of its pose: nothing changes for it, and it leaves the
// `sloshing` set, so a still vessel costs nothing.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "liquid/vessel_cache.hpp"
#include "liquid/world_data.hpp"

namespace pourlab::liquid {

namespace {

// Below these the surface is still (docs/slosh.md, "Still surfaces"): a slope of 1e-6 moves
// the edge of a 10 cm surface by 5e-6 cm, a rate of 1e-5 /s decays under it within a step.
constexpr double kStillSlope = 1e-6;
constexpr double kStillRate = 1e-5;
constexpr double kStillDrive = 1e-6;  // |a_h| / g
// A pose change implying more than 10 g across is a placement (a script or a test putting the
// vessel somewhere, a snapshot's pose), not a hand's motion: a hand shaking hard reaches 2-5
// g, a 5 cm swing at 20 rad/s 2 g. It does not drive the surface.
constexpr double kPlacementDrive = 10.0;

// The mode is derived for the orientation rounded to 1/64 rad (0.9 degrees) and the volume
// and viscosity to 1/16 of an octave (4.4 %; w moves by at most half that, in a shallow
// fill): a tilting hand re-derives it every few dozen steps, not every step (the mesh pass
// was a quarter of the paper scene's step at 1/256 rad), and the result is a pure function
// of the key (so the sleeping and never-sleeping worlds agree bit for bit).
constexpr double kAngleQuantum = 1.0 / 64.0;
constexpr double kVolumeSteps = 16.0;

const SloshMode& mode_for(const WorldData& w, VesselSlot& v, double g) {
  const auto& o = v.pose.orientation;
  const double vol = to_cc(v.total);
  const double nu = mixture_viscosity(w, v);
  const std::array<std::int64_t, 5> key{std::llround(o.theta / kAngleQuantum), std::llround(o.phi / kAngleQuantum),
                                        std::llround(o.psi / kAngleQuantum),
                                        std::llround(std::log2(std::max(vol, 1e-9)) * kVolumeSteps),
                                        std::llround(std::log2(nu) * kVolumeSteps)};
  SloshSlot& s = v.slosh;
  if (!s.has_mode || s.mode_key != key) {
    const geometry::Orientation q{static_cast<double>(key[0]) * kAngleQuantum,
                                  static_cast<double>(key[1]) * kAngleQuantum,
                                  static_cast<double>(key[2]) * kAngleQuantum};
    const double qv = std::exp2(static_cast<double>(key[3]) / kVolumeSteps);
    s.mode = slosh_mode(*v.def.shape, q, qv, g, std::exp2(static_cast<double>(key[4]) / kVolumeSteps));
    s.mode_key = key;
    s.has_mode = true;
  }
  return s.mode;
}

void still(VesselSlot& v) {
  v.slosh.slope = Vec3::Zero();
  v.slosh.rate = Vec3::Zero();
  v.slosh.active = false;
}

bool same_bits(const geometry::Orientation& a, const geometry::Orientation& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

void slosh_vessel(WorldData& w, std::uint32_t index) {
  VesselSlot& v = w.vessels[index];
  VesselPoseCache& c = v.cache;
  SloshSlot& s = v.slosh;
  const geometry::Orientation before = c.liquid;
  c.prev_liquid = before;
  c.liquid_step = w.steps + 1;  // the step about to run (run_step counts it first)
  const double g = w.def.gravity.norm();
  const SloshMode* mode = nullptr;
  // A still surface in a vessel that did not move this step nor the last: every
  // vessel-fixed point's velocity is exactly 0 now and was before, so there is no drive and
  // nothing to step, whatever the mode. The mode is not derived (it is a pure function of
  // its key, so deriving it later gives the same): a cup held still under a tap changes its
  // volume's key every few steps and used to re-derive it for nothing.
  const bool unmoved_and_still = !s.active && s.ref_velocity == Vec3::Zero() && same_pose_bits(v.pose, v.prev_pose);
  if (!unmoved_and_still && v.total > 0 && g > 0) {
    mode = &mode_for(w, v, g);
    if (!mode->valid) mode = nullptr;
  }
  if (!mode) {
    // (also the unmoved, still vessel: its surface is level already, so this changes nothing)
    still(v);
    s.ref_velocity = Vec3::Zero();
  } else {
    const Vec3 vel = point_velocity(w, v, mode->centre_local);
    Vec3 acc = (vel - s.ref_velocity) / w.def.dt;
    s.ref_velocity = vel;
    acc.y() = 0;
    Vec3 eq = acc / g;
    if (!(eq.norm() <= kPlacementDrive)) eq = Vec3::Zero();  // also NaN or infinite
    if (!(std::isfinite(vel.x()) && std::isfinite(vel.y()) && std::isfinite(vel.z()))) {
      still(v);
      s.ref_velocity = Vec3::Zero();
    } else if (s.active || eq.norm() > kStillDrive) {
      Vec3 slope = Vec3::Zero(), rate = Vec3::Zero();
      for (int i = 0; i < 2; ++i) {
        const Vec3& e = mode->axis[i];
        double x = s.slope.dot(e), r = s.rate.dot(e);
        const double target = std::clamp(eq.dot(e), -kMaxSloshSlope, kMaxSloshSlope);
        slosh_axis_step(x, r, mode->omega[i], mode->zeta[i], target, w.def.dt);
        slope += x * e;
        rate += r * e;
      }
      // Past the largest slope the surface would break: hold it there, and stop its motion
      // outwards (it can swing back at once).
      const double n = slope.norm();
      if (n > kMaxSloshSlope) {
        const Vec3 dir = slope / n;
        slope = dir * kMaxSloshSlope;
        rate -= std::max(0.0, rate.dot(dir)) * dir;
      }
      s.slope = slope;
      s.rate = rate;
      s.active = true;
      if (!(std::isfinite(slope.x()) && std::isfinite(slope.z()) && std::isfinite(rate.x()) && std::isfinite(rate.z())))
        still(v);
      else if (slope.norm() < kStillSlope && rate.norm() < kStillRate && eq.norm() <= kStillDrive)
        still(v);
    }
  }
  if (!s.active) {
    c.liquid = v.pose.orientation;
    c.liquid_capacity = c.capacity;
    c.liquid_pour_point = c.pour_point;
  } else {
    const geometry::Shape& shape = *v.def.shape;
    const Vec3 n = (Vec3::UnitY() + s.slope).normalized();
    c.liquid = liquid_orientation(c.rot, n);
    const geometry::Mat3 r = geometry::rotation(c.liquid);
    const geometry::Shape::AtOrientation at = shape.at_orientation(c.liquid, r, 0);
    // From the shape's table over the tilt where it has one (docs/slosh.md, "Cost"): the
    // plane's orientation is new every step, and its volume cut was most of the slosh's cost.
    c.liquid_capacity = shape.capacity_tilted(at.up);
    // F at the liquid orientation is in the frame where the plane is level; the same point of
    // the vessel in world axes.
    const Vec3 f_local = r.transpose() * at.pour_point;
    c.liquid_pour_point = c.rot * f_local;
  }
  if (!same_bits(before, c.liquid)) w.touched.add(index);
}

}  // namespace pourlab::liquid
