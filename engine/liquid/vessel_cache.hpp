#pragma once
// Per-step derived values of a vessel (rotation, capacity, pour point) and small helpers
// over a vessel's contents.
#include "liquid/world_data.hpp"

namespace pourlab::liquid {

/// Recomputes v.cache from v.pose and v.prev_pose, and v.level from its contents and U.
void refresh_cache(const WorldData& w, VesselSlot& v);

}  // namespace pourlab::liquid
