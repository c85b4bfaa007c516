// Stage "dip" (docs/model.md 3.2): vessels dipped into another's liquid raise its level by what
// they displace (8)-(11); where the surface stands above a dipped vessel's pour point, liquid
// flows in (12)-(16) until the levels meet or the vessel is full (submerged). A vessel lifted
// out keeps what it holds: skimming needs nothing more.
#include <algorithm>
#include <cmath>
#include <numeric>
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

constexpr std::size_t kPairwise = 64;  // up to this many vessels every one is a candidate

DipCell cell_at(const DipState& d, const Vec3& p) {
  const auto index = [&d](double x) {
    const double q = std::floor(x / d.cell);
    return static_cast<std::int64_t>(std::clamp(q, -1e15, 1e15));
  };
  return DipCell{index(p.x()), index(p.y()), index(p.z())};
}

/// Fills d.near with the vessels (ascending) that can be within reach of a vessel at p: all
/// of them when they are few, else those in the 27 cells around p's. The cells are twice
/// the largest radius across, so every vessel within reach (the sum of two radii) is there.
void gather_near(const WorldData& w, DipState& d, const Vec3& p) {
  d.near.clear();
  const std::size_t n = w.vessels.size();
  if (n <= kPairwise) {
    for (std::size_t k = 0; k < n; ++k) d.near.push_back(static_cast<int>(k));
    return;
  }
  const DipCell c = cell_at(d, p);
  for (std::int64_t dx = -1; dx <= 1; ++dx)
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dz = -1; dz <= 1; ++dz) {
        const auto it = d.grid.find(DipCell{c.x + dx, c.y + dy, c.z + dz});
        if (it != d.grid.end()) d.near.insert(d.near.end(), it->second.begin(), it->second.end());
      }
  std::sort(d.near.begin(), d.near.end());
}

/// The first vessel (by index) whose cavity holds the lowest point of j's body, or -1.
int find_pot(const WorldData& w, DipState& d, std::size_t j) {
  gather_near(w, d, w.vessels[j].pose.position);
  for (int k : d.near)
    if (static_cast<std::size_t>(k) != j && in_cavity_of(w, j, static_cast<std::size_t>(k))) return k;
  return -1;
}

/// Every vessel's pot, found from scratch (and the grid made anew).
void find_all_pots(const WorldData& w, DipState& d) {
  const std::size_t n = w.vessels.size();
  double r_max = 0;
  for (const auto& v : w.vessels) r_max = std::max(r_max, v.catch_shape->radius);
  d.cell = std::max(2.0 * r_max, 1e-6);
  d.grid.clear();
  d.cell_of.assign(n, DipCell{0, 0, 0});
  if (n > kPairwise)
    for (std::size_t k = 0; k < n; ++k) {
      d.cell_of[k] = cell_at(d, w.vessels[k].pose.position);
      d.grid[d.cell_of[k]].push_back(static_cast<int>(k));  // ascending within a cell
    }
  for (VesselSet* s : {&d.in_a_pot, &d.related, &d.scratch}) s->resize(n);
  d.contact.resize(n, 0);
  d.in_a_pot.clear();
  d.pot.assign(n, -1);
  d.where.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    d.where[j] = w.vessels[j].pose.position;
    d.pot[j] = find_pot(w, d, j);
    if (d.pot[j] >= 0) d.in_a_pot.add(j);
  }
  d.stale = false;
}

/// The pots again after the vessels in w.moved moved: whether j's lowest point is in k's
/// cavity can have changed only if j or k moved, and a k that moved can hold (or have held)
/// only a j within reach of where it is or was. Those are found again; every other answer
/// stands, so the pots are the ones find_all_pots would find.
void refind_pots(WorldData& w, DipState& d) {
  VesselSet& again = d.scratch;
  again.clear();
  const auto add_within_reach = [&](std::size_t k, const Vec3& p) {
    gather_near(w, d, p);
    const double rk = w.vessels[k].catch_shape->radius;
    for (int j : d.near) {
      // A little past the reach in_cavity_of tests: a superset is only more work.
      const double reach = (rk + w.vessels[static_cast<std::size_t>(j)].catch_shape->radius) * (1.0 + 1e-9) + 1e-9;
      if ((w.vessels[static_cast<std::size_t>(j)].pose.position - p).squaredNorm() <= reach * reach)
        again.add(static_cast<std::size_t>(j));
    }
  };
  const bool gridded = w.vessels.size() > kPairwise;
  for (std::uint32_t k : w.moved.sorted()) {
    again.add(k);
    add_within_reach(k, d.where[k]);
    const Vec3& now = w.vessels[k].pose.position;
    if (gridded) {
      const DipCell c = cell_at(d, now);
      if (!(c == d.cell_of[k])) {
        auto old = d.grid.find(d.cell_of[k]);
        old->second.erase(std::find(old->second.begin(), old->second.end(), static_cast<int>(k)));
        if (old->second.empty()) d.grid.erase(old);
        std::vector<int>& in = d.grid[c];
        in.insert(std::lower_bound(in.begin(), in.end(), static_cast<int>(k)), static_cast<int>(k));
        d.cell_of[k] = c;
      }
    }
    d.where[k] = now;
    add_within_reach(k, now);
  }
  for (std::uint32_t j : again.sorted()) {
    d.pot[j] = find_pot(w, d, j);
    if (d.pot[j] >= 0) d.in_a_pot.add(j);
  }
  d.in_a_pot.keep_if([&](std::uint32_t j) { return d.pot[j] >= 0; });
}

/// j's pot once mutual claims are settled: two vessels each "in" the other cannot both be
/// right, so the smaller stays in the larger (ties: the lower index stays in).
int settled_pot(const WorldData& w, const DipState& d, std::size_t j) {
  const int k = d.pot[j];
  if (k < 0 || d.pot[static_cast<std::size_t>(k)] != static_cast<int>(j)) return k;
  const std::size_t a = std::min(j, static_cast<std::size_t>(k)), b = std::max(j, static_cast<std::size_t>(k));
  const bool a_smaller = w.vessels[a].catch_shape->radius <= w.vessels[b].catch_shape->radius;
  return (a_smaller ? b : a) == j ? -1 : k;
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
  DipState& d = w.dip;
  if (d.stale || d.pot.size() != w.vessels.size() || !w.def.sleep_still_vessels) find_all_pots(w, d);
  else if (!w.moved.empty()) refind_pots(w, d);
  // Each pot's members, pots in index order and members gathered in index order.
  std::vector<std::pair<std::uint32_t, int>> pot_member;
  for (std::uint32_t j : d.in_a_pot.sorted()) {
    const int k = settled_pot(w, d, j);
    if (k >= 0) pot_member.emplace_back(static_cast<std::uint32_t>(k), static_cast<int>(j));
  }
  std::sort(pot_member.begin(), pot_member.end());
  // A vessel that held others a step ago and holds none now displaces nothing.
  for (std::uint32_t k : d.pots) {
    const bool still_a_pot = std::binary_search(pot_member.begin(), pot_member.end(), std::make_pair(k, -1),
                                                [](const auto& x, const auto& y) { return x.first < y.first; });
    if (!still_a_pot) {
      w.vessels[k].displaced = 0;
      w.touched.add(k);
    }
  }
  d.pots.clear();
  std::vector<int> members;
  for (std::size_t g = 0; g < pot_member.size();) {
    const std::size_t k = pot_member[g].first;
    members.clear();
    for (; g < pot_member.size() && pot_member[g].first == k; ++g) members.push_back(pot_member[g].second);
    d.pots.push_back(static_cast<std::uint32_t>(k));
    w.touched.add(k);
    auto& vk = w.vessels[k];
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
      w.touched.add(static_cast<std::size_t>(target));
      sol = solve_dip(problem_for(w, k, members));
      w.stats.dip_solver_evaluations += sol.evaluations;
      if (moved == 0) break;
    }
    vk.displaced = sol.displaced;
    const double surface = vk.pose.position.y() + sol.level;
    for (int j : members) {
      const auto& vj = w.vessels[static_cast<std::size_t>(j)];
      const bool touching = surface > vj.pose.position.y() + vj.cache.lowest_outer;
      // (16): full and under the surface at its pour point: submerged (surface not drawn).
      const bool submerged = touching &&
                             surface >= vj.pose.position.y() + vj.cache.pour_point.y() - kLevelEps &&
                             to_cc(vj.total) >= vj.cache.capacity - 1e-6;
      d.contact[static_cast<std::size_t>(j)] = static_cast<std::uint8_t>((touching ? 1u : 0u) | (submerged ? 2u : 0u));
    }
  }
  VesselSet& visit = d.related;
  visit.add_from(d.in_a_pot);
  for (std::uint32_t j : visit.sorted()) {
    auto& v = w.vessels[j];
    const bool touching = (d.contact[j] & 1u) != 0, submerged = (d.contact[j] & 2u) != 0;
    d.contact[j] = 0;
    const int now = touching ? settled_pot(w, d, j) : -1;
    if (now != v.dipped_into) {
      if (v.dipped_into >= 0) record_event(w, EventType::undipped, static_cast<int>(j), v.dipped_into, 0);
      if (now >= 0) record_event(w, EventType::dipped, static_cast<int>(j), now, 0);
      v.dipped_into = now;
    }
    if (submerged && !v.submerged) record_event(w, EventType::submerged, static_cast<int>(j), now, v.total);
    v.submerged = submerged;
  }
  visit.keep_if([&](std::uint32_t j) { return w.vessels[j].dipped_into >= 0 || w.vessels[j].submerged; });
}

}  // namespace pourlab::liquid
