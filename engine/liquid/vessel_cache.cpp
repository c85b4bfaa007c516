// Derived per-step values of a vessel and helpers over its contents.
#include "liquid/vessel_cache.hpp"

#include <algorithm>
#include <numeric>

namespace pourlab::liquid {

// Most vessels stand still most of the time (every cup on a table; the held one between
// moves of the hand), and at a few particles per vessel the rotations (three sincos each),
// capacity, pour point and level solve of every vessel were most of a step (the rain
// benchmark at 1e3 particles and 100 cups).
void refresh_cache(const WorldData& w, VesselSlot& v) {
  (void)w;
  const geometry::Shape& s = *v.def.shape;
  const auto& o = v.pose.orientation;
  VesselPoseCache& c = v.cache;
  c.prev_rot = c.derived_for == v.prev_pose.orientation ? c.rot : geometry::rotation(v.prev_pose.orientation);
  if (c.derived_for != o) {
    c.rot = geometry::rotation(o);
    const geometry::Shape::AtOrientation at = s.at_orientation(o, c.rot, geometry::Shape::kWithCapacity | geometry::Shape::kWithLowestOuter);
    c.capacity = at.capacity;
    c.pour_point = at.pour_point;
    c.lowest_outer = at.lowest_outer;
    c.derived_for = o;
  }
}

// Only World::vessel() reads the level, so it is solved there, when asked and its inputs
// changed: a cup filling under a stream needs one solve per frame that looks, not one per
// step (at 1e4 particles over 100 cups the solves were a third of the step).
void update_level(VesselSlot& v) {
  VesselPoseCache& c = v.cache;
  // The sloshing plane's level (docs/slosh.md): at the liquid orientation, the vessel's own
  // while the surface is still.
  const VesselPoseCache::LevelInput in{v.cache.liquid, to_cc(v.total) + v.displaced};
  if (c.level_for == in) return;
  v.level = v.def.shape->level(in.orientation, in.volume);
  c.level_for = in;
}

std::vector<Quanta> proportional_split(std::span<const Quanta> contents, Quanta total, Quanta amount) {
  const std::size_t nk = contents.size();
  std::vector<Quanta> share(nk, 0);
  if (amount <= 0 || total <= 0) return share;
  amount = std::min(amount, total);
  if (nk == 1) {
    share[0] = amount;
    return share;
  }
  // share_k = floor(amount * c_k / total) in 128-bit integers (exact), then the quanta left
  // over go one each to the kinds with the largest remainders.
  std::vector<std::pair<__int128, std::size_t>> rem;
  Quanta given = 0;
  for (std::size_t k = 0; k < nk; ++k) {
    const __int128 num = static_cast<__int128>(amount) * contents[k];
    share[k] = static_cast<Quanta>(num / total);
    given += share[k];
    rem.emplace_back(num % total, k);
  }
  std::stable_sort(rem.begin(), rem.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t i = 0; given < amount && i < rem.size(); ++i) {
    if (share[rem[i].second] < contents[rem[i].second]) {
      ++share[rem[i].second];
      ++given;
    }
  }
  return share;
}

std::vector<Quanta> proportional_split(const VesselSlot& v, Quanta amount) {
  return proportional_split(std::span<const Quanta>(v.contents), v.total, amount);
}

double mixture_viscosity(const WorldData& w, const VesselSlot& v) {
  if (v.contents.size() == 1 || v.total <= 0) return kinematic_viscosity(w.def.kinds[0]);
  double sum = 0;
  for (std::size_t k = 0; k < v.contents.size(); ++k)
    sum += static_cast<double>(v.contents[k]) * kinematic_viscosity(w.def.kinds[k]);
  return sum / static_cast<double>(v.total);
}

Vec3 point_velocity(const WorldData& w, const VesselSlot& v, const Vec3& local) {
  const Vec3 now = v.pose.position + v.cache.rot * local;
  const Vec3 before = v.prev_pose.position + v.cache.prev_rot * local;
  return (now - before) / w.def.dt;
}

}  // namespace pourlab::liquid
