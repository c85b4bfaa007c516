// Derived per-step values of a vessel and helpers over its contents.
#include "liquid/vessel_cache.hpp"

#include <algorithm>
#include <numeric>

namespace pourlab::liquid {

void refresh_cache(const WorldData& w, VesselSlot& v) {
  (void)w;
  const geometry::Shape& s = *v.def.shape;
  const auto& o = v.pose.orientation;
  v.cache.rot = geometry::rotation(o);
  v.cache.prev_rot = geometry::rotation(v.prev_pose.orientation);
  v.cache.capacity = s.capacity(o);
  v.cache.pour_point = s.pour_point(o);
  v.cache.lowest_outer = s.lowest_outer(o);
  v.level = s.level(o, to_cc(v.total) + v.displaced);
}

std::vector<Quanta> proportional_split(const VesselSlot& v, Quanta amount) {
  const std::size_t nk = v.contents.size();
  std::vector<Quanta> share(nk, 0);
  if (amount <= 0 || v.total <= 0) return share;
  amount = std::min(amount, v.total);
  if (nk == 1) {
    share[0] = amount;
    return share;
  }
  // share_k = floor(amount * c_k / total) in 128-bit integers (exact), then the quanta left
  // over go one each to the kinds with the largest remainders.
  std::vector<std::pair<__int128, std::size_t>> rem;
  Quanta given = 0;
  for (std::size_t k = 0; k < nk; ++k) {
    const __int128 num = static_cast<__int128>(amount) * v.contents[k];
    share[k] = static_cast<Quanta>(num / v.total);
    given += share[k];
    rem.emplace_back(num % v.total, k);
  }
  std::stable_sort(rem.begin(), rem.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t i = 0; given < amount && i < rem.size(); ++i) {
    if (share[rem[i].second] < v.contents[rem[i].second]) {
      ++share[rem[i].second];
      ++given;
    }
  }
  return share;
}

Vec3 point_velocity(const WorldData& w, const VesselSlot& v, const Vec3& local) {
  const Vec3 now = v.pose.position + v.cache.rot * local;
  const Vec3 before = v.prev_pose.position + v.cache.prev_rot * local;
  return (now - before) / w.def.dt;
}

}  // namespace pourlab::liquid
