// The per-vessel values derived from a pose (rotation, capacity, pour point, level) are kept
// while a vessel does not turn (vessel_cache.cpp): whatever a vessel did before, they must be
// what a vessel put at that pose afresh has, bit for bit.
#include <gtest/gtest.h>

#include <vector>

#include "geometry/geometry.hpp"
#include "liquid/liquid.hpp"
#include "world_helpers.hpp"

namespace pourlab::liquid {
namespace {

using testing::at;

World world_with_cup(const Pose& pose, VesselId& id) {
  World w(testing::audited());
  id = testing::add_vessel(w, "frustum:r0=3,r1=4,h=8", pose, VesselDef{}.name, {20.0});
  return w;
}

TEST(VesselCache, KeptValuesAreWhatAFreshVesselAtThePoseHas) {
  // Still, tilted, still there, back upright, moved without turning, upright again.
  const std::vector<Pose> poses = {at(0, 5, 0), at(0, 5, 0, 0.0, 0.4), at(0, 5, 0, 0.0, 0.4), at(0, 5, 0),
                                   at(3, 6, 0), at(3, 6, 0)};
  VesselId id;
  World moved = world_with_cup(poses[0], id);
  for (const Pose& p : poses) {
    moved.set_pose(id, p);
    moved.step();
    VesselId fresh_id;
    World fresh = world_with_cup(p, fresh_id);
    fresh.step();
    const VesselState a = moved.vessel(id), b = fresh.vessel(fresh_id);
    EXPECT_EQ(a.capacity_cc, b.capacity_cc);
    EXPECT_EQ(a.pour_point, b.pour_point);
    EXPECT_EQ(a.level, b.level);
    EXPECT_EQ(a.volume_cc, b.volume_cc);
  }
  testing::expect_exact_ledger(moved);
}

}  // namespace
}  // namespace pourlab::liquid
