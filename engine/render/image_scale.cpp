// Pictures made smaller (render.hpp): a menu card's picture is drawn at twice its size and
// halved, which antialiases its edges without a multisampled framebuffer.
#include "render/render.hpp"

#include <algorithm>

namespace pourlab::render {

Image half_size(const Image& in) {
  Image out;
  out.width = std::max(1, in.width / 2);
  out.height = std::max(1, in.height / 2);
  out.rgba.assign(static_cast<std::size_t>(out.width) * out.height * 4, 0);
  if (in.width <= 0 || in.height <= 0) return out;
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      // The 2 x 2 block, clamped at the far edge of a picture one pixel wide or high.
      const int x0 = std::min(2 * x, in.width - 1), x1 = std::min(2 * x + 1, in.width - 1);
      const int y0 = std::min(2 * y, in.height - 1), y1 = std::min(2 * y + 1, in.height - 1);
      for (int c = 0; c < 4; ++c) {
        const auto at = [&](int px, int py) {
          return static_cast<int>(in.rgba[(static_cast<std::size_t>(py) * in.width + px) * 4 + c]);
        };
        const int sum = at(x0, y0) + at(x1, y0) + at(x0, y1) + at(x1, y1);
        out.rgba[(static_cast<std::size_t>(y) * out.width + x) * 4 + c] = static_cast<std::uint8_t>((sum + 2) / 4);
      }
    }
  }
  return out;
}

}  // namespace pourlab::render
