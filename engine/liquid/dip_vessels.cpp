// Stage "dip" (docs/model.md 3.2): vessels dipped into another's liquid raise its level by what
// they displace (8)-(11); where the surface stands above a dipped vessel's pour point, liquid
// flows in (12)-(16) until the levels meet or the vessel is full (submerged). A vessel lifted
// out keeps what it holds: skimming needs nothing more.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>
#include <vector>

#include "liquid/dip_solver.hpp"
#include "liquid/world_data.hpp"

namespace pourlab::liquid {

namespace {

constexpr double kLevelEps = 1e-7;   // cm: surfaces closer than this count as level
constexpr double kVolumeEps = 1e-9;  // cc: one quantum

/// Whether vessel j's lowest body point is in vessel k's cavity (k within reach first).
bool in_cavity_of(const WorldData& w, std::size_t j, std::size_t k) {
  const auto& vj = w.vessels[j];
  const auto& vk = w.vessels[k];
  const double reach = vj.catch_shape->radius + vk.catch_shape->radius;
  if ((vj.pose.position - vk.pose.position).squaredNorm() > reach * reach) return false;
  const Vec3 bottom = vj.pose.position + Vec3(0.0, vj.cache.lowest_outer, 0.0);
  return vk.def.shape->inside_cavity(vk.cache.rot.transpose() * (bottom - vk.pose.position));
}

/// For every vessel j, the first vessel k (by index) whose cavity holds the lowest point of
/// j's body, or -1. Only vessels within reach (the sum of their radii) can hold it, so a few
/// vessels are compared pairwise and many through a grid of cells twice the largest radius,
/// where those within reach are in neighbouring cells: linear in the count, not quadratic
/// (10,000 vessels took minutes a step), with the same answers.
std::vector<int> pots_of(const WorldData& w) {
  const std::size_t n = w.vessels.size();
  std::vector<int> pot(n, -1);
  constexpr std::size_t kPairwise = 64;
  if (n <= kPairwise) {
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t k = 0; k < n; ++k)
        if (k != j && in_cavity_of(w, j, k)) {
          pot[j] = static_cast<int>(k);
          break;
        }
    return pot;
  }
  double r_max = 0;
  for (const auto& v : w.vessels) r_max = std::max(r_max, v.catch_shape->radius);
  const double cell = std::max(2.0 * r_max, 1e-6);
  const auto index = [cell](double x) {
    const double q = std::floor(x / cell);
    return static_cast<std::int64_t>(std::clamp(q, -1e15, 1e15));
  };
  struct Key {
    std::int64_t x, y, z;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return static_cast<std::size_t>((static_cast<std::uint64_t>(k.x) * 0x9e3779b97f4a7c15ull) ^
                                      (static_cast<std::uint64_t>(k.y) * 0xc2b2ae3d27d4eb4full) ^
                                      (static_cast<std::uint64_t>(k.z) * 0x165667b19e3779f9ull));
    }
  };
  std::unordered_map<Key, std::vector<int>, KeyHash> cells;
  const auto key_of = [&](const Vec3& p) { return Key{index(p.x()), index(p.y()), index(p.z())}; };
  for (std::size_t k = 0; k < n; ++k) cells[key_of(w.vessels[k].pose.position)].push_back(static_cast<int>(k));
  std::vector<int> near;
  for (std::size_t j = 0; j < n; ++j) {
    const Key c = key_of(w.vessels[j].pose.position);
    near.clear();
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find(Key{c.x + dx, c.y + dy, c.z + dz});
          if (it != cells.end()) near.insert(near.end(), it->second.begin(), it->second.end());
        }
    std::sort(near.begin(), near.end());  // the lowest index first, as the pairwise pass
    for (int k : near)
      if (static_cast<std::size_t>(k) != j && in_cavity_of(w, j, static_cast<std::size_t>(k))) {
        pot[j] = k;
        break;
      }
  }
  return pot;
}

DipProblem problem_for(const WorldData& w, std::size_t k, const std::vector<int>& members) {
  const auto& pot = w.vessels[k];
  DipProblem p;
  p.pot = pot.def.shape.get();
  p.orientation = pot.pose.orientation;
  p.volume = to_cc(pot.total);
  for (int j : members) {
    const auto& v = w.vessels[static_cast<std::size_t>(j)];
    p.dipped.push_back({v.def.shape.get(), v.pose.orientation, pot.pose.position.y() - v.pose.position.y()});
  }
  return p;
}

/// Moves `q` quanta from pot to vessel, kinds in proportion, counted as the vessel's inflow;
/// returns what moved.
Quanta transfer(VesselSlot& from, VesselSlot& to, Quanta q) {
  q = std::min(q, from.total);
  if (q <= 0) return 0;
  const std::vector<Quanta> share = proportional_split(from, q);
  Quanta moved = 0;
  for (std::size_t k = 0; k < share.size(); ++k) {
    from.contents[k] -= share[k];
    from.total -= share[k];
    vessel_add(to, static_cast<KindId>(k), share[k]);
    to.flow.inflow[k] += share[k];
    moved += share[k];
  }
  return moved;
}

}  // namespace

void dip_vessels(WorldData& w) {
  const std::size_t n = w.vessels.size();
  std::vector<int> pot = pots_of(w);
  // Two vessels each "in" the other cannot both be right; keep the smaller one in the larger.
  for (std::size_t j = 0; j < n; ++j) {
    const int k = pot[j];
    if (k >= 0 && pot[static_cast<std::size_t>(k)] == static_cast<int>(j)) {
      const bool j_smaller = w.vessels[j].catch_shape->radius <= w.vessels[static_cast<std::size_t>(k)].catch_shape->radius;
      pot[j_smaller ? static_cast<std::size_t>(k) : j] = -1;
    }
  }
  std::vector<bool> touching(n, false), submerged(n, false);
  // Each pot's members in index order, gathered in one pass (not a pass per pot).
  std::vector<std::vector<int>> members_of(n);
  for (std::size_t j = 0; j < n; ++j)
    if (pot[j] >= 0) members_of[static_cast<std::size_t>(pot[j])].push_back(static_cast<int>(j));
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<int>& members = members_of[k];
    auto& vk = w.vessels[k];
    if (members.empty()) {
      vk.displaced = 0;
      continue;
    }
    // Inflow, lowest pour point first: each pass either fills one vessel or brings the
    // surface down to one vessel's pour point, so |members| + 1 passes suffice.
    std::sort(members.begin(), members.end(), [&](int a, int b) {
      const auto& va = w.vessels[static_cast<std::size_t>(a)];
      const auto& vb = w.vessels[static_cast<std::size_t>(b)];
      const double fa = va.pose.position.y() + va.cache.pour_point.y();
      const double fb = vb.pose.position.y() + vb.cache.pour_point.y();
      return fa < fb || (fa == fb && a < b);
    });
    DipSolution sol = solve_dip(problem_for(w, k, members));
    w.stats.dip_solver_evaluations += sol.evaluations;
    for (std::size_t pass = 0; pass <= members.size(); ++pass) {
      const double surface = vk.pose.position.y() + sol.level;
      int target = -1;
      for (int j : members) {
        const auto& vj = w.vessels[static_cast<std::size_t>(j)];
        const double fy = vj.pose.position.y() + vj.cache.pour_point.y();
        const double room = vj.cache.capacity - to_cc(vj.total);
        if (fy < surface - kLevelEps && room > kVolumeEps) {
          target = j;
          break;
        }
      }
      if (target < 0) break;
      auto& vj = w.vessels[static_cast<std::size_t>(target)];
      // (12)-(15): the pot's liquid above the level of vessel j's pour point, with j's body
      // counted whole (U_j = Vm_j+), is what can flow in; j takes at most its room.
      const double hf = vj.pose.position.y() + vj.cache.pour_point.y() - vk.pose.position.y();
      const DipProblem prob = problem_for(w, k, members);
      const double above = prob.volume - (vk.def.shape->volume(vk.pose.orientation, hf) - displaced_volume(prob, hf));
      if (above <= kVolumeEps) break;
      const double room = vj.cache.capacity - to_cc(vj.total);
      const Quanta moved = transfer(vk, vj, to_quanta(std::min(above, room)));
      vj.step_inflow += moved;
      sol = solve_dip(problem_for(w, k, members));
      w.stats.dip_solver_evaluations += sol.evaluations;
      if (moved == 0) break;
    }
    vk.displaced = sol.displaced;
    const double surface = vk.pose.position.y() + sol.level;
    for (int j : members) {
      const auto& vj = w.vessels[static_cast<std::size_t>(j)];
      const auto ju = static_cast<std::size_t>(j);
      touching[ju] = surface > vj.pose.position.y() + vj.cache.lowest_outer;
      // (16): full and under the surface at its pour point: submerged (surface not drawn).
      submerged[ju] = touching[ju] &&
                      surface >= vj.pose.position.y() + vj.cache.pour_point.y() - kLevelEps &&
                      to_cc(vj.total) >= vj.cache.capacity - 1e-6;
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    auto& v = w.vessels[j];
    const int now = touching[j] ? pot[j] : -1;
    if (now != v.dipped_into) {
      if (v.dipped_into >= 0) record_event(w, EventType::undipped, static_cast<int>(j), v.dipped_into, 0);
      if (now >= 0) record_event(w, EventType::dipped, static_cast<int>(j), now, 0);
      v.dipped_into = now;
    }
    if (submerged[j] && !v.submerged) record_event(w, EventType::submerged, static_cast<int>(j), now, v.total);
    v.submerged = submerged[j];
  }
}

}  // namespace pourlab::liquid
