// The 2D layer (hud_build.hpp).
#include "render/hud_build.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace pourlab::render {

namespace {

struct Painter {
  const Font& font;
  std::vector<Vertex2D>& out;
  float wu = 0, wv = 0;

  void tri(float x0, float y0, float x1, float y1, float x2, float y2, const float c[4]) {
    out.push_back({x0, y0, wu, wv, c[0], c[1], c[2], c[3]});
    out.push_back({x1, y1, wu, wv, c[0], c[1], c[2], c[3]});
    out.push_back({x2, y2, wu, wv, c[0], c[1], c[2], c[3]});
  }
  void rect(float x0, float y0, float x1, float y1, const float c[4]) {
    tri(x0, y0, x1, y0, x1, y1, c);
    tri(x0, y0, x1, y1, x0, y1, c);
  }
  void disc(float cx, float cy, float r, const float c[4]) {
    constexpr int n = 40;
    for (int i = 0; i < n; ++i) {
      const float a0 = 2.0f * std::numbers::pi_v<float> * i / n;
      const float a1 = 2.0f * std::numbers::pi_v<float> * (i + 1) / n;
      tri(cx, cy, cx + r * std::cos(a0), cy + r * std::sin(a0), cx + r * std::cos(a1),
          cy + r * std::sin(a1), c);
    }
  }
  void ring(float cx, float cy, float r, float w, const float c[4]) {
    constexpr int n = 48;
    for (int i = 0; i < n; ++i) {
      const float a0 = 2.0f * std::numbers::pi_v<float> * i / n;
      const float a1 = 2.0f * std::numbers::pi_v<float> * (i + 1) / n;
      const float c0 = std::cos(a0), s0 = std::sin(a0), c1 = std::cos(a1), s1 = std::sin(a1);
      tri(cx + r * c0, cy + r * s0, cx + (r + w) * c0, cy + (r + w) * s0, cx + (r + w) * c1,
          cy + (r + w) * s1, c);
      tri(cx + r * c0, cy + r * s0, cx + (r + w) * c1, cy + (r + w) * s1, cx + r * c1,
          cy + r * s1, c);
    }
  }
  // A block of lines on a translucent panel; `right` aligns it to the right edge at x.
  void panel(const std::vector<std::string>& lines, float x, float y, bool right, int size) {
    if (lines.empty()) return;
    float w = 0;
    for (const auto& l : lines) w = std::max(w, font.width(l, size));
    const float lh = font.line_height(size);
    const float pad = 8;
    const float x0 = right ? x - w - 2 * pad : x;
    const float bg[4] = {0.05f, 0.06f, 0.08f, 0.62f};
    rect(x0, y, x0 + w + 2 * pad, y + lh * lines.size() + 2 * pad, bg);
    const float fg[4] = {0.96f, 0.96f, 0.94f, 1.0f};
    float ty = y + pad;
    for (const auto& l : lines) {
      font.add_text(l, x0 + pad, ty, size, fg, out);
      ty += lh;
    }
  }
};

}  // namespace

Eigen::Vector2d bubble_offset(const geometry::Orientation& o) {
  const Eigen::Vector3d up = geometry::rotation(o) * Eigen::Vector3d::UnitY();
  // The bubble rises to the high side of the rim, opposite the up axis' lean. Seen from the
  // front camera, world +x is screen right and world +z (towards the viewer) screen down.
  const double full = std::sin(kBubbleFullScaleDeg * std::numbers::pi / 180.0);
  Eigen::Vector2d b(-up.x() / full, -up.z() / full);
  const double n = b.norm();
  if (n > 1.0) b /= n;
  return b;
}

void build_hud(const Scene& scene, int width, int height, const Font& font,
               const std::vector<ScreenLabel>& labels, std::vector<Vertex2D>& out) {
  Painter p{font, out};
  font.white_texel(p.wu, p.wv);
  const float W = static_cast<float>(width), H = static_cast<float>(height);

  for (const auto& l : labels) {
    const float bg[4] = {1.0f, 1.0f, 1.0f, 0.75f};
    const float fg[4] = {0.55f, 0.08f, 0.05f, 1.0f};
    const float tw = font.width(l.text, 0);
    const float lh = font.line_height(0);
    p.rect(l.x + 4, l.y - lh * 0.5f - 2, l.x + tw + 12, l.y + lh * 0.5f + 2, bg);
    font.add_text(l.text, l.x + 8, l.y - lh * 0.5f, 0, fg, out);
  }

  p.panel(scene.hud_left, 10, 10, false, 0);
  p.panel(scene.hud_right, W - 10, 10, true, 0);

  if (scene.level.shown) {
    const float r = std::clamp(H * 0.09f, 30.0f, 90.0f);
    const float cx = W - r - 24, cy = H - r - 24;
    const double tilt = geometry::tilt_angle(scene.level.orientation) * 180.0 / std::numbers::pi;
    const float face[4] = {0.08f, 0.1f, 0.1f, 0.7f};
    const float rim[4] = {0.9f, 0.9f, 0.9f, 0.9f};
    const float mark[4] = {0.9f, 0.9f, 0.9f, 0.6f};
    p.disc(cx, cy, r, face);
    p.ring(cx, cy, r, 2.0f, rim);
    const float tol = static_cast<float>(r * kLevelToleranceDeg / kBubbleFullScaleDeg);
    const float bubble_r = std::max(tol, r * 0.16f);
    p.ring(cx, cy, bubble_r + 2.0f, 1.5f, mark);
    p.rect(cx - r, cy - 0.75f, cx + r, cy + 0.75f, mark);
    p.rect(cx - 0.75f, cy - r, cx + 0.75f, cy + r, mark);
    const Eigen::Vector2d b = bubble_offset(scene.level.orientation) * (r - bubble_r);
    const float ok[4] = {0.3f, 0.9f, 0.35f, 0.95f};
    const float warn[4] = {0.98f, 0.75f, 0.2f, 0.95f};
    const float bad[4] = {0.95f, 0.3f, 0.25f, 0.95f};
    const float* c = tilt < kLevelToleranceDeg ? ok : (tilt < 4 * kLevelToleranceDeg ? warn : bad);
    p.disc(cx + static_cast<float>(b.x()), cy + static_cast<float>(b.y()), bubble_r, c);
    char text[48];
    std::snprintf(text, sizeof text, "tilt %.1f deg", tilt);
    const float fg[4] = {0.96f, 0.96f, 0.94f, 1.0f};
    font.add_text(text, cx - font.width(text, 0) * 0.5f, cy - r - font.line_height(0) - 4, 0,
                  fg, out);
  }

  if (!scene.banner.empty()) {
    const float tw = font.width(scene.banner, 1);
    const float lh = font.line_height(1);
    const float x = (W - tw) * 0.5f, y = H * 0.42f;
    const float bg[4] = {0.05f, 0.06f, 0.08f, 0.75f};
    const float fg[4] = {1.0f, 0.92f, 0.55f, 1.0f};
    p.rect(x - 16, y - 10, x + tw + 16, y + lh + 10, bg);
    font.add_text(scene.banner, x, y, 1, fg, out);
  }
}

}  // namespace pourlab::render
