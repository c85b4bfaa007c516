// Stage "catch" (MODEL.md 3.1, equations (6)-(7)), plus removal below the kill height
// (drained) and on the floor (spilled).
//
// The test runs in each vessel's moving frame. A particle goes from p0 (at t - dt) to p1
// (at t); the vessel from pose (C0, R0) to (C1, R1). In vessel coordinates the particle goes
// from q0 = R0^T (p0 - C0) to q1 = R1^T (p1 - C1), and the vessel stands still, so a fast
// cup sweeping through the stream is seen as a fast stream through a still cup and the
// segment q0 -> q1 is tested against the mouth and the outer wall: nothing tunnels.
//
// Broad phase: the particle can touch the vessel only if, at some tau in [0, 1],
// |p(tau) - C(tau)| <= r with both moving linearly. With Cm = (C0 + C1) / 2,
// |p(tau) - Cm| <= |p(tau) - C(tau)| + |C(tau) - Cm| <= r + |C1 - C0| / 2, so the segment
// p0 -> p1 coming within r + |C1 - C0| / 2 of Cm is a necessary condition.
#include <algorithm>
#include <cmath>
#include <limits>

#include "liquid/world_data.hpp"

namespace pourlab::liquid {

namespace {

// A run-off particle is put this far outside the surface it hit (cm): far enough that float
// rounding of the world position cannot put it back inside.
constexpr double kSkin = 2e-3;
// Liquid on a flat outside face (an upturned cup's bottom) does not balance there: it runs
// towards the edge at this speed (cm/s) so it always leaves.
constexpr double kRunOffSpeed = 5.0;

enum class Outcome { none, caught, ran_off, pushed_out };

struct Hit {
  Outcome outcome = Outcome::none;
  double t = 2.0;
  Vec3 position, prev;  // new particle state (world) for ran_off / pushed_out
};

Hit test_vessel(const WorldData& w, const VesselSlot& v, const Vec3& p0, const Vec3& p1) {
  const CatchShape& cs = *v.catch_shape;
  const Vec3 q0 = v.cache.prev_rot.transpose() * (p0 - v.prev_pose.position);
  const Vec3 q1 = v.cache.rot.transpose() * (p1 - v.pose.position);
  Hit hit;
  if (!cs.near(q0, q1)) return hit;  // within the sphere but nowhere near the body
  if (!w.def.swept_catch) {
    if (v.def.shape->inside_cavity(q1)) {
      hit.outcome = Outcome::caught;
      hit.t = 1.0;
    }
    return hit;
  }

  double t_mouth = std::numeric_limits<double>::infinity();
  const double s0 = cs.mouth_normal.dot(q0 - cs.mouth_centre);
  const double s1 = cs.mouth_normal.dot(q1 - cs.mouth_centre);
  if (s0 > 0.0 && s1 <= 0.0) {  // crosses the mouth's plane inwards
    const double t = s0 / (s0 - s1);
    if (cs.in_mouth(q0 + t * (q1 - q0))) t_mouth = t;
  }
  const geometry::Shape& shape = *v.def.shape;
  double t_wall = 2.0;
  Vec3 normal;
  const bool wall = cs.first_hit(q0, q1, t_wall, normal);
  if (t_mouth <= 1.0 && (!wall || t_mouth <= t_wall + 1e-12)) {
    hit.outcome = Outcome::caught;
    hit.t = t_mouth;
    return hit;
  }
  if (wall) {
    // Run off: keep the motion along the surface, drop the part into it, and add a drift
    // away from the vessel's axis so nothing rests on a level face.
    const Vec3 qh = q0 + t_wall * (q1 - q0);
    Vec3 vl = (q1 - q0) / w.def.dt;
    const double vn = vl.dot(normal);
    if (vn < 0.0) vl -= vn * normal;
    Vec3 radial(qh.x(), 0.0, qh.z());
    radial -= radial.dot(normal) * normal;
    if (radial.squaredNorm() < 1e-12) radial = Vec3::UnitX() - normal.x() * normal;
    if (radial.squaredNorm() > 1e-12) vl += kRunOffSpeed * radial.normalized();
    // The mesh is a tessellation of the analytic body: where its faces lie inside the true
    // surface, step on out along the normal until the body's own test agrees.
    Vec3 q = qh + kSkin * normal;
    for (int k = 0; k < 64 && shape.inside_outer(q); ++k) q += (kSkin + 0.01 * k) * normal;
    const Vec3 pos = v.pose.position + v.cache.rot * q;
    const Vec3 vel = point_velocity(w, v, q) + v.cache.rot * vl;
    hit.outcome = Outcome::ran_off;
    hit.t = t_wall;
    hit.position = pos;
    hit.prev = pos - vel * w.def.dt;
    return hit;
  }
  if (shape.inside_cavity(q1)) {
    // Inside without crossing the mouth: born there (a tap inside a vessel, a pour from a
    // vessel dipped in this one) or the mouth swept over it. Either way it is this vessel's.
    hit.outcome = Outcome::caught;
    hit.t = 1.0;
    return hit;
  }
  if (shape.inside_outer(q1)) {
    // In the wall itself (the vessel moved onto it): back to where it was relative to the
    // vessel if that was outside, else out along the radius; it moves with the vessel.
    Vec3 q = q0;
    if (shape.inside_outer(q0)) {
      const double n = q1.norm();
      q = (n > 1e-12 ? Vec3(q1 / n) : Vec3(Vec3::UnitY())) * (cs.radius + kSkin);
    }
    const Vec3 pos = v.pose.position + v.cache.rot * q;
    hit.outcome = Outcome::pushed_out;
    hit.t = 1.0;
    hit.position = pos;
    hit.prev = pos - point_velocity(w, v, q) * w.def.dt;
  }
  return hit;
}

}  // namespace

void catch_particles(WorldData& w) {
  std::vector<SweptSphere> spheres;
  spheres.reserve(w.vessels.size());
  for (const auto& v : w.vessels) {
    const Vec3 c0 = v.prev_pose.position, c1 = v.pose.position;
    spheres.push_back({0.5 * (c0 + c1), v.catch_shape->radius + 0.5 * (c1 - c0).norm() + 1e-3});
  }
  w.broad.build(spheres);

  auto& p = w.particles;
  const float kill = static_cast<float>(w.def.kill_height);
  const float floor = w.def.has_floor ? static_cast<float>(w.def.floor_height)
                                      : -std::numeric_limits<float>::infinity();
  const float low = std::max(kill, floor);
  // Pass 1, a tight loop over two float arrays: which particles need a look at all (near a
  // vessel's heights, or below the floor or the kill height). Most of a falling stream
  // does not, and this pass costs about what the move does.
  std::vector<std::uint32_t>& look = w.scratch_indices;
  look.clear();
  const float* ys = p.y.data();
  const float* pys = p.py.data();
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!w.broad.reject(pys[i], ys[i]) || ys[i] < low) look.push_back(static_cast<std::uint32_t>(i));
  }
  // Pass 2 over those, in order; removals are collected and done in one ordered compaction.
  std::vector<int> candidates;
  std::vector<std::uint32_t>& gone = w.scratch_gone;
  gone.clear();
  for (std::size_t li = 0; li < look.size(); ++li) {
    const std::size_t i = look[li];
    bool removed = false;
    if (!w.broad.reject(p.py[i], p.y[i])) {
      const Vec3 p0(p.px[i], p.py[i], p.pz[i]);
      const Vec3 p1(p.x[i], p.y[i], p.z[i]);
      w.broad.query(p0, p1, candidates);
      w.stats.broad_candidates += candidates.size();
      Hit best;
      int best_vessel = -1;
      for (int c : candidates) {
        const Hit h = test_vessel(w, w.vessels[static_cast<std::size_t>(c)], p0, p1);
        if (h.outcome != Outcome::none && h.t < best.t) {
          best = h;
          best_vessel = c;
        }
      }
      if (best.outcome == Outcome::caught) {
        auto& v = w.vessels[static_cast<std::size_t>(best_vessel)];
        vessel_add(v, p.kind[i], p.quanta[i]);
        v.flow.caught += p.quanta[i];
        v.step_caught += p.quanta[i];
        ++w.stats.caught;
        removed = true;
      } else if (best.outcome == Outcome::ran_off || best.outcome == Outcome::pushed_out) {
        p.x[i] = static_cast<float>(best.position.x());
        p.y[i] = static_cast<float>(best.position.y());
        p.z[i] = static_cast<float>(best.position.z());
        p.px[i] = static_cast<float>(best.prev.x());
        p.py[i] = static_cast<float>(best.prev.y());
        p.pz[i] = static_cast<float>(best.prev.z());
        ++w.stats.ran_off;
      }
    }
    if (!removed) {
      if (p.y[i] < kill) {
        w.flows[p.kind[i]].drained += p.quanta[i];
        w.step_drained += p.quanta[i];
        removed = true;
      } else if (p.y[i] < floor) {
        w.flows[p.kind[i]].spilled += p.quanta[i];
        w.step_spilled += p.quanta[i];
        removed = true;
      }
    }
    if (removed) {
      gone.push_back(static_cast<std::uint32_t>(i));
      ++w.stats.removed;
    }
  }
  p.remove_sorted(gone);
}

}  // namespace pourlab::liquid
