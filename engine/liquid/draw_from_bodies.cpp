// Vessels drawing from flowing bodies (issue 19; docs/flow.md, "A vessel in a body"): a
// vessel whose mouth is under a body's surface fills through it, from the cell under the
// mouth's centre, at the rate an orifice gives for the head that drives the liquid in --
// the surface outside over the liquid inside, plus the flow's velocity head where the mouth
// faces into the current (a Pitot tube's stagnation head) -- so a jug held against the
// current fills faster and higher than one held with it. A vessel lifted out keeps what it
// holds. A vessel moving through a body stirs it (stir, below).
#include <algorithm>
#include <cmath>
#include <span>

#include "liquid/vessel_cache.hpp"
#include "liquid/world_data.hpp"

namespace pourlab::liquid {

namespace {

/// How fast a vessel moving through a body drags the water it passes through towards its own
/// velocity (s): the relaxation time of the stirring (a ladle's or a paddle's motion).
constexpr double kStirTime = 0.05;

/// A vessel that reaches under a body's surface stirs it: in the cells within its radius of
/// its centre (in x, z) whose surface is above the vessel's lowest point, the water's
/// velocity relaxes towards the vessel's at the rate 1 / kStirTime. Momentum only: no
/// liquid moves, so the ledger is untouched.
void stir(const WorldData& w, const VesselSlot& v, FlowBody& b) {
  const Vec3 vel = (v.pose.position - v.prev_pose.position) / w.def.dt;
  if (vel.x() == 0.0 && vel.z() == 0.0) return;
  const double lowest = v.pose.position.y() + v.cache.lowest_outer;
  const double r = v.catch_shape->radius;
  const double k = std::min(1.0, w.def.dt / kStirTime);
  const Vec3& o = b.def.origin;
  const int i0 = std::max(0, static_cast<int>(std::floor((v.pose.position.x() - r - o.x()) / b.cell)));
  const int i1 = std::min(b.nx - 1, static_cast<int>(std::floor((v.pose.position.x() + r - o.x()) / b.cell)));
  const int j0 = std::max(0, static_cast<int>(std::floor((v.pose.position.z() - r - o.z()) / b.cell)));
  const int j1 = std::min(b.nz - 1, static_cast<int>(std::floor((v.pose.position.z() + r - o.z()) / b.cell)));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const std::size_t c = b.cell_index(i, j);
      const double h = b.depth(c);
      if (!b.open[c] || h < kBodyDryDepth || o.y() + b.bed[c] + h <= lowest) continue;
      const double dx = o.x() + (i + 0.5) * b.cell - v.pose.position.x(), dz = o.z() + (j + 0.5) * b.cell - v.pose.position.z();
      if (dx * dx + dz * dz > r * r) continue;
      double hu = b.hu[c] + k * (h * vel.x() - b.hu[c]), hw = b.hw[c] + k * (h * vel.z() - b.hw[c]);
      cap_speed(hu, hw, h);  // no faster than any flow of the body
      b.hu[c] = hu;
      b.hw[c] = hw;
    }
}

/// The orifice's discharge coefficient (a sharp-edged hole: 0.6 in every handbook; the
/// same default as VesselDef::discharge_coefficient).
constexpr double kMouthDischarge = 0.6;

/// The mouth polygon's area (cm^2), by the shoelace formula in its own plane.
double mouth_area(const CatchShape& cs) {
  double a = 0;
  const auto& p = cs.mouth_polygon;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) a += p[j][0] * p[i][1] - p[i][0] * p[j][1];
  return 0.5 * std::abs(a);
}

/// Quanta a vessel draws this step from body cell c (0 if its mouth is not under the
/// surface or nothing drives the liquid in).
Quanta draw_rate(const WorldData& w, VesselSlot& v, const FlowBody& b, std::size_t c, const Vec3& mouth,
                 const Vec3& normal, double g) {
  const double surface = b.def.origin.y() + b.bed[c] + b.depth(c);
  const double h = b.depth(c);
  if (h < kBodyDryDepth) return 0;
  // The part of the mouth's disc under the surface: its vertical half-extent e about the
  // centre (a level mouth, e = 0, is all under or not at all).
  const double r = std::sqrt(v.catch_shape->mouth_outer2);
  const double e = r * std::sqrt(std::max(0.0, 1.0 - normal.y() * normal.y()));
  const double under = e > 1e-9 ? std::clamp((surface - (mouth.y() - e)) / (2.0 * e), 0.0, 1.0) : (surface > mouth.y() ? 1.0 : 0.0);
  if (under <= 0.0) return 0;
  // The liquid inside (its surface's world height) against the head outside.
  update_level(v);
  const double inside = v.pose.position.y() + v.level;
  const Vec3 flow(b.hu[c] / h, 0.0, b.hw[c] / h);
  const Vec3 vessel_velocity = (v.pose.position - v.prev_pose.position) / w.def.dt;
  const double into = std::max(0.0, -(flow - vessel_velocity).dot(normal));  // towards the mouth
  const double head = surface + into * into / (2.0 * g) - std::max(inside, mouth.y() - e);
  if (head <= 0.0) return 0;
  const double rate = kMouthDischarge * under * mouth_area(*v.catch_shape) * std::sqrt(2.0 * g * head);
  return to_quanta(rate * w.def.dt);
}

}  // namespace

void draw_from_bodies(WorldData& w) {
  const double g = -w.def.gravity.y();
  const std::size_t nk = w.def.kinds.size();
  for (std::size_t i = 0; i < w.vessels.size(); ++i) {
    VesselSlot& v = w.vessels[i];
    const Vec3 mouth = v.pose.position + v.cache.rot * v.catch_shape->mouth_centre;
    const Vec3 normal = v.cache.rot * v.catch_shape->mouth_normal;
    for (FlowBody& b : w.bodies) {
      const long at = b.cell_at(mouth.x(), mouth.z());
      if (at < 0) continue;
      const auto c = static_cast<std::size_t>(at);
      Quanta want = draw_rate(w, v, b, c, mouth, normal, g);
      // No more than the cell holds, nor than the vessel can hold at its orientation.
      const Quanta room = std::max<Quanta>(0, to_quanta(v.cache.capacity) - v.total);
      want = std::min({want, b.total[c], room});
      if (want <= 0) continue;
      const std::vector<Quanta> part =
          proportional_split(std::span<const Quanta>(b.q.data() + c * b.kinds, b.kinds), b.total[c], want);
      // The water drawn takes its momentum with it: the cell's velocity stays what it was.
      const double keep = static_cast<double>(b.total[c] - want) / static_cast<double>(b.total[c]);
      b.hu[c] *= keep;
      b.hw[c] *= keep;
      for (std::size_t k = 0; k < nk; ++k) {
        if (part[k] == 0) continue;
        b.q[c * b.kinds + k] -= part[k];
        b.total[c] -= part[k];
        b.drawn_by_kind[k] += part[k];
        vessel_add(v, static_cast<KindId>(k), part[k]);
        v.flow.inflow[k] += part[k];
        v.step_inflow += part[k];
      }
      w.touched.add(i);
      break;  // a mouth is over one body
    }
    // After it drew: the water it stirs is what is left.
    for (FlowBody& b : w.bodies) stir(w, v, b);
  }
}

}  // namespace pourlab::liquid
