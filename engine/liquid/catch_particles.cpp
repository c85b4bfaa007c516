// The catch test of the particle pass (docs/model.md 3.1, equations (6)-(7)), removal below the
// kill height (drained) and on the floor (spilled), and the stage "catch", which hands what
// the pass caught to the vessels.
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

#include "liquid/catch_particles.hpp"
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
  Vec3 position = Vec3::Zero(), prev = Vec3::Zero();  // new state (world): ran_off, pushed_out
};

Hit test_vessel(const WorldData& w, const VesselSlot& v, const Vec3& p0, const Vec3& p1) {
  const CatchShape& cs = *v.catch_shape;
  const Vec3 q0 = v.cache.prev_rot.transpose() * (p0 - v.prev_pose.position);
  const Vec3 q1 = v.cache.rot.transpose() * (p1 - v.pose.position);
  Hit hit;
  if (!cs.near(q0, q1)) return hit;  // within the sphere but nowhere near the body
  if (cs.beyond_reach(q0, q1)) return hit;  // in the box's corners, off the round body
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
  if (cs.below_mouth) {
    // The body is below the mouth plane (s <= kPlaneTol). A path above it touches nothing.
    constexpr double tol = 2.0 * CatchShape::kPlaneTol;
    if (s0 > tol && s1 > tol) return hit;
    // A path that comes down through the plane, not grazing it, and crosses it inside the
    // mouth's inner disc: before the crossing it is above every wall, so it is caught there.
    if (s0 > tol && s1 <= 0.0 && s0 - s1 >= 1e-3 * (q1 - q0).norm()) {
      const double t = s0 / (s0 - s1);
      const Vec3 d = q0 + t * (q1 - q0) - cs.mouth_centre;
      const double du = d.dot(cs.mouth_u), dw = d.dot(cs.mouth_w);
      if (du * du + dw * dw <= cs.mouth_inner2 * (1.0 - 1e-6)) {
        hit.outcome = Outcome::caught;
        hit.t = t;
        return hit;
      }
    }
  }
  const geometry::Shape& shape = *v.def.shape;
  double t_wall = 2.0;
  Vec3 normal;
  bool wall = cs.first_hit(q0, q1, t_wall, normal);
  if (s0 > 0.0 && s1 <= 0.0) {  // crosses the mouth's plane inwards
    const double t = s0 / (s0 - s1);
    const Vec3 at = q0 + t * (q1 - q0);
    if (cs.in_mouth(at)) {
      t_mouth = t;
    } else if (t < t_wall && shape.inside_outer(at - 1e-4 * cs.mouth_normal)) {
      // On the rim's top, between the mouth and the outer edge: the outer meshes are open
      // there, so this is the wall test for it (a thick rim is a flat face, normal up).
      wall = true;
      t_wall = t;
      normal = cs.mouth_normal;
    }
  }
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
    hit.prev = previous_position(w, pos, vel);
    return hit;
  }
  // Inside without crossing the mouth: born there (a tap inside a vessel, a pour from a
  // vessel dipped in this one), so it started inside too: this vessel's. One that started
  // outside the body came through the wall where the tessellation lies inside the true
  // surface (liquid running down a thin bowl's outside did, a little each step, so the
  // smaller the step the more it "caught"): it is put back out like one found in the wall.
  // (The analytic tests are pure, so each is asked only when its answer can matter.)
  const bool end_in_cavity = shape.inside_cavity(q1);
  if (end_in_cavity && (shape.inside_outer(q0) || shape.inside_cavity(q0))) {
    hit.outcome = Outcome::caught;
    hit.t = 1.0;
    return hit;
  }
  if (end_in_cavity || shape.inside_outer(q1)) {
    // In the wall itself (the vessel moved onto it, or the wall test missed a grazing
    // path): back to where it was relative to the vessel if that was outside, else out
    // along the radius. It moves with the vessel plus the run-off drift away from the axis,
    // so a particle put back again and again still gets kRunOffSpeed * dt further out each
    // time and leaves: nothing stays on a vessel forever.
    Vec3 radial(q0.x(), 0.0, q0.z());
    radial = radial.squaredNorm() > 1e-12 ? Vec3(radial.normalized()) : Vec3(Vec3::UnitX());
    Vec3 q = q0 + (kRunOffSpeed * w.def.dt) * radial;
    if (shape.inside_outer(q)) q = q0;
    if (shape.inside_outer(q)) {
      const double n = q1.norm();
      q = (n > 1e-12 ? Vec3(q1 / n) : Vec3(Vec3::UnitY())) * (cs.radius + kSkin);
    }
    const Vec3 pos = v.pose.position + v.cache.rot * q;
    hit.outcome = Outcome::pushed_out;
    hit.t = 1.0;
    hit.position = pos;
    hit.prev = previous_position(w, pos, point_velocity(w, v, q) + v.cache.rot * (kRunOffSpeed * radial));
  }
  return hit;
}

/// The bounds outside which test_vessel answers `none` (broad_phase.hpp).
/// A vessel standing still this step: test_vessel answers only for a segment whose box meets
/// the box B of the outer mesh (CatchShape::near), and everything it then finds -- a mouth
/// crossing, a wall hit, an end inside the analytic body -- lies within B up to the
/// tessellation's error, so B grown by more than that error, rotated and placed, bounds it.
/// A moving one: its swept sphere (the bound derived at the top of this file).
VesselBounds catch_bounds(const VesselSlot& v) {
  const CatchShape& cs = *v.catch_shape;
  VesselBounds b;
  const Vec3 c0 = v.prev_pose.position, c1 = v.pose.position;
  const bool still = c0 == c1 && v.prev_pose.orientation == v.pose.orientation;
  if (still) {
    const Vec3 lo = cs.outer_min - Vec3::Constant(cs.pad), hi = cs.outer_max + Vec3::Constant(cs.pad);
    b.lo = Vec3::Constant(1e300);
    b.hi = Vec3::Constant(-1e300);
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 q((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(), (corner & 4) ? hi.z() : lo.z());
      const Vec3 p = c1 + v.cache.rot * q;
      b.lo = b.lo.cwiseMin(p);
      b.hi = b.hi.cwiseMax(p);
    }
    return b;
  }
  b.sphere = true;
  b.centre = 0.5 * (c0 + c1);
  b.radius = cs.radius + 0.5 * (c1 - c0).norm() + 1e-3;
  b.lo = b.centre - Vec3::Constant(b.radius);
  b.hi = b.centre + Vec3::Constant(b.radius);
  return b;
}

}  // namespace

void prepare_catch(WorldData& w) {
  // A vessel place_vessels did not visit has the pose and previous pose it had a step ago,
  // so the bounds it had then; when no vessel was visited the grid stands as it is.
  const std::size_t n = w.vessels.size();
  const bool fresh = w.catch_bounds.size() != n;
  if (fresh) {
    w.catch_bounds.resize(n);
    for (std::size_t i = 0; i < n; ++i) w.catch_bounds[i] = catch_bounds(w.vessels[i]);
  } else {
    for (std::uint32_t i : w.placed.sorted()) w.catch_bounds[i] = catch_bounds(w.vessels[i]);
  }
  // Only the visited vessels' cells are made again; a world whose stages visit every
  // vessel builds the whole grid whenever one changed, as before (tests/liquid/sleep_test.cpp
  // steps the two side by side).
  if (fresh || !w.def.sleep_still_vessels) {
    w.broad.build(w.catch_bounds);
  } else if (!w.placed.empty()) {
    w.broad.update(w.catch_bounds, w.placed.sorted());
  }
  const float kill = static_cast<float>(w.def.kill_height);
  w.catch_floor = w.def.has_floor ? static_cast<float>(w.def.floor_height)
                                  : -std::numeric_limits<float>::infinity();
  w.catch_low = std::max(kill, w.catch_floor);
  // Flowing bodies (docs/flow.md): a particle that goes under one's surface joins it, so
  // below the highest surface every particle is asked (none of this without a body).
  if (!w.bodies.empty()) {
    double top = -1e300;
    for (const FlowBody& b : w.bodies) top = std::max(top, b.top);
    // Rounded up, so a particle just under the surface in double is under it in float too.
    w.bodies_top = std::nextafter(static_cast<float>(top), std::numeric_limits<float>::infinity());
    w.catch_low = std::max(w.catch_low, w.bodies_top);
  }
  // Zero between steps (settle_catches clears what it used): only its size can change.
  const std::size_t cells = n * w.def.kinds.size();
  if (w.step_catch.size() != cells) w.step_catch.assign(cells, 0);
  w.caught_into.resize(n);
}

bool catch_particle(WorldData& w, const ParticleRef& p) {
  const Vec3 p0(p.px, p.py, p.pz);
  const Vec3 p1(p.x, p.y, p.z);
  std::vector<int>& candidates = w.scratch_candidates;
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
    // Handed to the vessel by the catch stage (settle_catches): the pass only counts.
    w.step_catch[static_cast<std::size_t>(best_vessel) * w.def.kinds.size() + p.kind] += p.quanta;
    w.caught_into.add(static_cast<std::size_t>(best_vessel));
    ++w.stats.caught;
    ++w.stats.removed;
    return true;
  }
  if (best.outcome == Outcome::ran_off || best.outcome == Outcome::pushed_out) {
    p.x = static_cast<float>(best.position.x());
    p.y = static_cast<float>(best.position.y());
    p.z = static_cast<float>(best.position.z());
    p.px = static_cast<float>(best.prev.x());
    p.py = static_cast<float>(best.prev.y());
    p.pz = static_cast<float>(best.prev.z());
    ++w.stats.ran_off;
  }
  return remove_below(w, p);
}

bool remove_below(WorldData& w, const ParticleRef& p) {
  if (!w.bodies.empty() && p.y < w.bodies_top && join_body(w, p.x, p.y, p.z, p.x - p.px, p.z - p.pz, p.kind, p.quanta)) {
    ++w.stats.removed;
    return true;
  }
  if (p.y < static_cast<float>(w.def.kill_height)) {
    w.flows[p.kind].drained += p.quanta;
    w.step_drained += p.quanta;
  } else if (p.y < w.catch_floor && p.py >= w.catch_floor) {
    // Landed: crossed the floor from above this step. Liquid already below the floor (a
    // vessel held under the table top poured it) falls on to the kill height: drained.
    w.flows[p.kind].spilled += p.quanta;
    w.step_spilled += p.quanta;
  } else {
    return false;
  }
  ++w.stats.removed;
  return true;
}

void settle_catches(WorldData& w) {
  const std::size_t nk = w.def.kinds.size();
  for (std::uint32_t i : w.caught_into.sorted()) {
    auto& v = w.vessels[i];
    for (std::size_t k = 0; k < nk; ++k) {
      Quanta& q = w.step_catch[i * nk + k];
      if (q == 0) continue;
      vessel_add(v, static_cast<KindId>(k), q);
      v.flow.caught[k] += q;
      v.step_caught += q;
      q = 0;
    }
    w.touched.add(i);
  }
  w.caught_into.clear();
}

}  // namespace pourlab::liquid
