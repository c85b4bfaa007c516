#pragma once
// Per-step derived values of a vessel (rotation, capacity, pour point) and small helpers
// over a vessel's contents.
#include <cstring>

#include "liquid/world_data.hpp"

namespace pourlab::liquid {

/// Bit for bit the same pose (a sleeping vessel must be exactly where a pass over it would
/// have left it, and a still one's velocity exactly 0; == would let -0.0 stand for 0.0).
inline bool same_pose_bits(const Pose& a, const Pose& b) {
  return std::memcmp(&a.position, &b.position, sizeof a.position) == 0 &&
         std::memcmp(&a.orientation, &b.orientation, sizeof a.orientation) == 0;
}

/// Brings v.cache up to v.pose and v.prev_pose.
void refresh_cache(const WorldData& w, VesselSlot& v);

/// v.level = H(orientation, contents + U), solved again only if either changed (on demand:
/// World::vessel()).
void update_level(VesselSlot& v);

/// A vessel's liquid's kinematic viscosity (cm^2/s): its kinds' in proportion to their
/// volumes (the first kind's when it is empty).
double mixture_viscosity(const WorldData& w, const VesselSlot& v);

}  // namespace pourlab::liquid
