#pragma once
// The CPU half of a scene set (render.hpp, SetDraw): its boxes -- splashback, the wall above
// it, the counter's front edge, the cabinets' carcass, doors and drawers, steel handles, the
// sink's rim -- and the taps' bodies (a riser standing on the counter, an arm and the
// nozzle, in place of the bare grey posts), in world coordinates. Each part is one range
// drawn with its material (set_shaders.cpp). Private to engine/render.
#include <array>

#include "render/mesh_build.hpp"
#include "render/render.hpp"

namespace pourlab::render {

/// The set's parts in the order of their materials (u_part in set_shaders.cpp).
enum class SetPart { edge, splashback, wall, carcass, door, steel, count };
constexpr int kSetParts = static_cast<int>(SetPart::count);

/// The splashback's tiles reach this high above the counter top; the wall goes on above.
constexpr double kSplashbackCm = 60;
/// The counter top's front edge is this thick; the doors hang below it.
constexpr double kCounterEdgeCm = 4;

/// Appends the set's boxes to `out`, part by part; `first[k]`, `count[k]` is part k's range
/// of vertices in `out` (all empty for SetKind::none).
void add_set_boxes(const SetDraw& set, double floor_y, Triangles& out,
                   std::array<int, kSetParts>& first, std::array<int, kSetParts>& count);

/// A tap's body for a set: its nozzle ending at the mouth, an arm back to a riser that
/// stands on the counter top at floor_y, a base and a lever. Without a set the taps stay
/// the bare posts of frame_geometry.cpp.
void add_tap_body(const TapDraw& tap, const SetDraw& set, double floor_y, Triangles& out);

}  // namespace pourlab::render
