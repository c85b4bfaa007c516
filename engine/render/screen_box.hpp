#pragma once
// A rectangle on the screen: what the HUD's panels, the cards and the vessels' projections
// cover, so panels can be placed where they cover no vessel. Private to engine/render.
#include <algorithm>

namespace pourlab::render {

/// A rectangle on the screen (window pixels, origin top left).
struct ScreenBox {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return !(x0 < x1 && y0 < y1); }
  /// The area shared with `o` (0 when they do not meet).
  float overlap(const ScreenBox& o) const {
    const float w = std::min(x1, o.x1) - std::max(x0, o.x0), h = std::min(y1, o.y1) - std::max(y0, o.y0);
    return w > 0 && h > 0 ? w * h : 0.0f;
  }
};

}  // namespace pourlab::render
